// The hot path (command, tick, view) must not touch the heap: count allocations around it.
#include <gtest/gtest.h>

#include "simplesoccer/game.hpp"
#include "simplesoccer/scripted.hpp"
#include "support/allocation_counter.hpp"

namespace {

namespace ss = simplesoccer;

TEST(Allocation, TicksCommandsAndViewsDoNotAllocate) {
  ss::Game game(ss::default_config(), 11, 11, 5);
  ss::BallChasers chasers(game);
  const long before = test_support::allocations();
  double checksum = 0.0;
  for (int i = 0; i < 3000 && !game.over(); ++i) {
    chasers.command(game);
    game.tick();
    for (int p = 0; p < game.player_count(); ++p)
      checksum += static_cast<double>(game.view(p).players().size());
    if (game.over()) game.reset(static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(test_support::allocations() - before, 0);
  EXPECT_GT(checksum, 0.0);
}

}  // namespace
