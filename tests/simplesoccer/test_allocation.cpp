// The hot path (command, tick, view) must not touch the heap: count allocations around it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "simplesoccer/game.hpp"
#include "simplesoccer/scripted.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Replacing the global allocation functions is how the count is taken; they forward to malloc.
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

namespace ss = simplesoccer;

TEST(Allocation, TicksCommandsAndViewsDoNotAllocate) {
  ss::Game game(ss::default_config(), 11, 11, 5);
  ss::BallChasers chasers(game);
  const long before = g_allocations.load();
  double checksum = 0.0;
  for (int i = 0; i < 3000 && !game.over(); ++i) {
    chasers.command(game);
    game.tick();
    for (int p = 0; p < game.player_count(); ++p) checksum += static_cast<double>(game.view(p).players().size());
    if (game.over()) game.reset(static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(checksum, 0.0);
}

}  // namespace
