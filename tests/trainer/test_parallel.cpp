// The one parallel loop: every item exactly once, on the workers asked for, and the first
// failure reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "parallel/parallel_for.hpp"

namespace {

TEST(ParallelFor, EveryItemOnceWhateverTheWorkerCount) {
  for (int workers : {1, 2, 3, 8, 100}) {
    std::vector<std::atomic<int>> seen(257);
    parallel::parallel_for(seen.size(), workers, [&](int, std::size_t i) { ++seen[i]; });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1) << workers << " workers";
  }
}

TEST(ParallelFor, WorkerIndicesStayBelowTheItems) {
  std::mutex m;
  std::set<int> workers;
  parallel::parallel_for(3, 8, [&](int w, std::size_t) {
    const std::lock_guard lock(m);
    workers.insert(w);
  });
  for (int w : workers) EXPECT_TRUE(w >= 0 && w < 3) << w;
}

TEST(ParallelFor, NoItemsNoCalls) {
  int calls = 0;
  parallel::parallel_for(0, 4, [&](int, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, TheFirstFailureStopsTheClaimingAndIsRethrown) {
  // With one worker the stop is exact: items 0-9 ran, 10 threw, nothing after it was claimed.
  // With two, how many the other worker finishes before it sees the stop depends on the
  // scheduler (under load, all of them), so only the rethrow is checked there.
  for (const int workers : {1, 2}) {
    std::atomic<int> done{0};
    try {
      parallel::parallel_for(100000, workers, [&](int, std::size_t i) {
        if (i == 10) throw std::runtime_error("item 10 failed");
        ++done;
      });
      ADD_FAILURE() << "no exception with " << workers << " workers";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 10 failed");
    }
    if (workers == 1) {
      EXPECT_EQ(done.load(), 10);
    }
  }
}

TEST(ParallelFor, WorkerCountDefaultsToTheCores) {
  EXPECT_EQ(parallel::worker_count(3), 3);
  EXPECT_GE(parallel::worker_count(0), 1);
  EXPECT_GE(parallel::worker_count(-2), 1);
}

}  // namespace
