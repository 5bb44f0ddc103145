// Where the Shoot skill and the team's planner shoot (skills/shot.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "skills/shot.hpp"

namespace {

using skills::Point;

const skills::ShotModel kModel{2.5, 0.94, 1.2};
const auto kRun = [](int cycles) { return 1.0 * cycles; };

skills::Aim aim(Point ball, const std::vector<Point>& opponents) {
  return skills::best_aim(ball, 52.5, 5.6, 9, opponents, kModel, kRun);
}

TEST(Shot, WithNobodyInTheWayTheMiddleOfTheGoal) {
  const skills::Aim a = aim({40, 10}, {});
  EXPECT_EQ(a.at.x, 52.5);
  EXPECT_EQ(a.at.y, 0);
  EXPECT_TRUE(std::isinf(a.margin) && a.margin > 0);
}

// A keeper off the middle leaves the far side open; the aim is the post it is furthest from.
TEST(Shot, AwayFromAKeeperOffTheMiddle) {
  const skills::Aim left = aim({40, 0}, {{51, -2}});
  EXPECT_DOUBLE_EQ(left.at.y, 5.6);
  const skills::Aim right = aim({40, 0}, {{51, 2}});
  EXPECT_DOUBLE_EQ(right.at.y, -5.6);
  EXPECT_GT(left.margin, 0);
}

// The margin is the room the opponent nearest to reaching the ball's way would lack: a keeper
// standing on the way has none, one that must run for the ball the more the later it gets there.
TEST(Shot, TheMarginCountsTheRunAndTheReach) {
  const skills::Aim blocked = aim({45, 0}, {{47, 0}, {47, 4}, {47, -4}});
  EXPECT_LT(blocked.margin, 0);
  const skills::Aim near = aim({50, 0}, {{51, 3}});
  const skills::Aim far = aim({30, 0}, {{51, 3}});
  EXPECT_GT(near.margin, far.margin);  // a shot from close gives it no time to run
  // Every opponent counts: a defender on the open side closes it.
  EXPECT_LT(aim({40, 0}, {{51, -2}, {46, 2.5}}).margin, aim({40, 0}, {{51, -2}}).margin);
}

}  // namespace
