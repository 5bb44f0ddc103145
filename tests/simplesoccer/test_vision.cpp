// The view diamond and what a player is told about what it sees.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace ss = simplesoccer;
using ss::Cell;

namespace {

// Is the ball visible when it sits at (dx, dy) from a player at (30, 15) facing `facing`?
bool ball_seen(const ss::Config& cfg, int dx, int dy, double facing = 0.0) {
  const ss::Game g = sstest::one_player(cfg, {30, 15}, facing, {30 + dx, 15 + dy});
  return g.view(0).ball.visible;
}

ss::Config narrow() {
  ss::Config cfg = sstest::quiet_config();
  cfg.view_angle = 90.0;
  cfg.view_length = 5.0;
  return cfg;
}

TEST(Vision, DiamondReachesViewLengthStraightAhead) {
  const ss::Config cfg = sstest::quiet_config();  // 135 degrees, 15 cells
  EXPECT_TRUE(ball_seen(cfg, 15, 0));
  EXPECT_FALSE(ball_seen(cfg, 16, 0));
  EXPECT_TRUE(ball_seen(cfg, 0, 0));  // own cell: distance 0, direction 0
}

TEST(Vision, DiamondEdgesAtNinetyDegreesFiveCells) {
  const ss::Config cfg = narrow();  // a square on its corner: vertices (0,0), (2.5,+-2.5), (5,0)
  EXPECT_TRUE(ball_seen(cfg, 5, 0));
  EXPECT_FALSE(ball_seen(cfg, 6, 0));
  EXPECT_TRUE(ball_seen(cfg, 2, 2));   // on the near edge (45 degrees)
  EXPECT_TRUE(ball_seen(cfg, 3, -2));  // on the far edge
  EXPECT_FALSE(ball_seen(cfg, 3, 3));
  EXPECT_FALSE(ball_seen(cfg, 1, 2));  // wider than 45 degrees
  EXPECT_TRUE(ball_seen(cfg, 4, 1));
  EXPECT_FALSE(ball_seen(cfg, 4, 2));
}

TEST(Vision, NothingBehindOrBesideIsSeen) {
  const ss::Config cfg = sstest::quiet_config();
  EXPECT_FALSE(ball_seen(cfg, -1, 0));
  EXPECT_FALSE(ball_seen(cfg, 0, 1));
  EXPECT_TRUE(ball_seen(cfg, 1, 2));   // 63.4 degrees < 67.5
  EXPECT_FALSE(ball_seen(cfg, 1, 3));  // 71.6 degrees
}

TEST(Vision, DiamondTurnsWithTheFacing) {
  const ss::Config cfg = narrow();
  EXPECT_TRUE(ball_seen(cfg, 0, 4, 90.0));
  EXPECT_FALSE(ball_seen(cfg, 4, 0, 90.0));
  EXPECT_TRUE(ball_seen(cfg, -3, -3, -135.0));
}

TEST(Vision, DirectionsAreRelativeAndClockwisePositive) {
  const ss::Config cfg = sstest::quiet_config();
  ss::Game g = sstest::one_player(cfg, {30, 15}, 0.0, {33, 18});  // south-east: to the right
  EXPECT_DOUBLE_EQ(g.view(0).ball.direction, 45.0);
  EXPECT_DOUBLE_EQ(g.view(0).ball.distance, std::hypot(3.0, 3.0));
  EXPECT_EQ(g.view(0).ball.cell, (Cell{33, 18}));
  g.place_player(0, {30, 15}, 90.0);  // facing south, the ball is now to the left
  EXPECT_DOUBLE_EQ(g.view(0).ball.direction, -45.0);
  g.place_ball({27, 18});
  EXPECT_DOUBLE_EQ(g.view(0).ball.direction, 45.0);
}

TEST(Vision, GoalsAreSeenAtTheMouthCentreAndMarkedAttackedOrDefended) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {50, 15}, 0.0, {30, 15});
  const ss::View& v = g.view(0);
  EXPECT_EQ(v.attacking, ss::Side::East);
  EXPECT_TRUE(v.attacked_goal().visible);
  EXPECT_EQ(v.attacked_goal().cell, (Cell{61, 15}));
  EXPECT_DOUBLE_EQ(v.attacked_goal().distance, 11.0);
  EXPECT_DOUBLE_EQ(v.attacked_goal().direction, 0.0);
  EXPECT_FALSE(v.defended_goal().visible);
  EXPECT_FALSE(v.ball.visible);
  EXPECT_EQ(v.self, (Cell{50, 15}));
  EXPECT_DOUBLE_EQ(v.facing, 0.0);
}

TEST(Vision, KickableIsReportedEvenWhenTheBallIsBehind) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {30, 15}, 0.0, {29, 15});
  EXPECT_FALSE(g.view(0).ball.visible);
  EXPECT_TRUE(g.view(0).ball_kickable);
}

TEST(Vision, OtherPlayersAreSeenWithIdAndTeam) {
  ss::Game g(sstest::quiet_config(), 2, 1, 3);
  g.place_player(0, {10, 10}, 0.0);
  g.place_player(1, {12, 10}, 0.0);
  g.place_player(2, {14, 11}, 180.0);
  const ss::View& v = g.view(0);
  ASSERT_EQ(v.players().size(), 2U);
  EXPECT_EQ(v.players()[0].id, 1);
  EXPECT_EQ(v.players()[0].team, ss::Side::West);
  EXPECT_DOUBLE_EQ(v.players()[0].distance, 2.0);
  EXPECT_EQ(v.players()[1].id, 2);
  EXPECT_EQ(v.players()[1].team, ss::Side::East);
  EXPECT_EQ(v.players()[1].cell, (Cell{14, 11}));
  EXPECT_EQ(g.view(1).players().size(), 1U);  // player 1 sees 2 but not 0 behind it
  EXPECT_EQ(g.view(2).team, ss::Side::East);
  EXPECT_EQ(g.view(2).attacking, ss::Side::West);
}

TEST(Angles, NormalisedToMinus180Exclusive180Inclusive) {
  EXPECT_DOUBLE_EQ(ss::normalize_degrees(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(ss::normalize_degrees(540.0), 180.0);
  EXPECT_DOUBLE_EQ(ss::normalize_degrees(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(ss::normalize_degrees(725.0), 5.0);
  EXPECT_DOUBLE_EQ(ss::normalize_degrees(NAN), 0.0);
}

}  // namespace
