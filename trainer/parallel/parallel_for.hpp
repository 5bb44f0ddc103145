// The one parallel loop of the trainer: items claimed in turn by a few worker threads, the
// calling thread being worker 0. Which worker plays which item never changes a result, since
// every item's outcome depends on the item alone; a worker index only selects per-worker
// resources (a simulator, an rcssserver pitch).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace parallel {

// `requested` workers, or one per core when it is 0 or less.
inline int worker_count(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Calls body(worker, i) for every i in [0, count) on min(workers, count) threads. The first
// exception stops the claiming of further items and is rethrown once every worker has ended.
template <typename Body>
void parallel_for(std::size_t count, int workers, Body&& body) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int worker) {
    try {
      for (std::size_t i; (i = next++) < count;) body(worker, i);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = count;
    }
  };
  const int n =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, workers)), count));
  {
    std::vector<std::jthread> pool;
    for (int k = 1; k < n; ++k) pool.emplace_back(work, k);
    work(0);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace parallel
