// Movement, quantisation, walls, kicks and goals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "support.hpp"

namespace ss = simplesoccer;
using ss::Cell;
using ss::Command;

namespace {

ss::Config native() {
  ss::Config cfg = sstest::quiet_config();
  cfg.robocup_emulation = false;
  return cfg;
}

TEST(Movement, DashMovesOneCellPerTickUntilItsCellsAreUsed) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 5}, 0.0, {30, 15});
  g.command(0, Command::dash(0.0, 100.0));  // 5 cells at full power
  g.tick();
  EXPECT_EQ(g.player_cell(0), (Cell{11, 5}));
  sstest::run(g, 10);
  EXPECT_EQ(g.player_cell(0), (Cell{15, 5}));
  EXPECT_EQ(g.stats().players[0].cells_moved, 5);
}

TEST(Movement, NewCommandSupersedesTheActionInProgress) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 5}, 0.0, {30, 15});
  g.command(0, Command::dash(0.0, 100.0));
  g.tick();
  g.command(0, Command::turn(90.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.player_cell(0), (Cell{11, 5}));
  EXPECT_DOUBLE_EQ(g.facing(0), 90.0);
}

TEST(Movement, PowerIsRoundedUpToWholeCells) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 5}, 0.0, {30, 15});
  g.command(0, Command::dash(0.0, 0.0));  // no power: no move
  sstest::run(g, 3);
  EXPECT_EQ(g.player_cell(0), (Cell{10, 5}));
  g.command(0, Command::dash(0.0, 2.0));  // 0.1 cells rounds up to 1
  sstest::run(g, 3);
  EXPECT_EQ(g.player_cell(0), (Cell{11, 5}));
  g.command(0, Command::dash(0.0, 21.0));  // 1.05 cells rounds up to 2
  sstest::run(g, 3);
  EXPECT_EQ(g.player_cell(0), (Cell{13, 5}));
  g.command(0, Command::dash(0.0, 250.0));  // clamped to 100%
  sstest::run(g, 10);
  EXPECT_EQ(g.player_cell(0), (Cell{18, 5}));
}

TEST(Movement, TurnIsRelativeAndNormalised) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 5}, 170.0, {30, 15});
  g.command(0, Command::turn(20.0));
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), -170.0);
  g.command(0, Command::turn(-10.0));
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 180.0);
}

// Every step lands on one of the 8 neighbours, and each cell is the ideal straight path rounded.
TEST(Quantisation, PathsAreNeighbourStepsAlongTheRoundedLine) {
  const ss::Config cfg = native();
  for (double dir = -179.0; dir <= 180.0; dir += 7.3) {
    ss::Game g = sstest::one_player(cfg, {30, 15}, 0.0, {0, 0});
    g.command(0, Command::dash(dir, 100.0));
    Cell prev = g.player_cell(0);
    const double c = std::cos(dir * ss::kDegToRad), s = std::sin(dir * ss::kDegToRad);
    const double major = std::max(std::abs(c), std::abs(s));
    for (int k = 1; k <= cfg.dash_cells_at_full_power; ++k) {
      g.tick();
      const Cell now = g.player_cell(0);
      EXPECT_LE(std::abs(now.x - prev.x), 1) << dir;
      EXPECT_LE(std::abs(now.y - prev.y), 1) << dir;
      EXPECT_FALSE(now == prev) << dir;
      EXPECT_LE(std::abs(now.x - (30 + k * c / major)), 0.5 + 1e-9) << dir;
      EXPECT_LE(std::abs(now.y - (15 + k * s / major)), 0.5 + 1e-9) << dir;
      prev = now;
    }
  }
}

TEST(Quantisation, DiagonalDashMovesDiagonally) {
  ss::Game g = sstest::one_player(native(), {10, 5}, 0.0, {30, 15});
  g.command(0, Command::dash(45.0, 60.0));  // 3 cells, clockwise = south-east
  sstest::run(g, 3);
  EXPECT_EQ(g.player_cell(0), (Cell{13, 8}));
}

TEST(Walls, PlayersStopAtTheBoundaryAndCannotEnterGoals) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {2, 15}, 180.0, {30, 15});
  g.command(0, Command::dash(0.0, 100.0));
  sstest::run(g, 6);
  EXPECT_EQ(g.player_cell(0), (Cell{0, 15}));  // (-1, 15) is the goal mouth: ball only
  g.place_player(0, {5, 1}, -90.0);
  g.command(0, Command::dash(0.0, 100.0));
  sstest::run(g, 6);
  EXPECT_EQ(g.player_cell(0), (Cell{5, 0}));
}

TEST(Walls, BallStopsDeadAtAWallWithoutRebounding) {
  ss::Game g = sstest::one_player(native(), {5, 3}, -90.0, {5, 2});
  g.command(0, Command::kick(0.0, 100.0));
  sstest::run(g, 30);
  EXPECT_EQ(g.ball(), (Cell{5, 0}));
  EXPECT_EQ(g.stats().ball_cells_moved, 2);
}

TEST(Walls, DiagonalKickIntoASideWallStopsAtTheWall) {
  ss::Game g = sstest::one_player(native(), {20, 3}, 0.0, {21, 2});
  g.command(0, Command::kick(-45.0, 100.0));  // north-east
  sstest::run(g, 30);
  EXPECT_EQ(g.ball(), (Cell{23, 0}));
}

TEST(Kick, ActsOnlyWithinKickableDistance) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 10}, 0.0, {12, 10});
  EXPECT_FALSE(g.kickable(0));
  g.command(0, Command::kick(0.0, 100.0));
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{12, 10}));
  EXPECT_EQ(g.stats().kicks[0], 0);
  g.place_ball({11, 11});  // diagonal neighbour: sqrt(2) <= 1.5
  EXPECT_TRUE(g.kickable(0));
  g.command(0, Command::kick(0.0, 40.0));  // 10 cells
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{12, 11}));
  EXPECT_EQ(g.stats().kicks[0], 1);
  EXPECT_EQ(g.stats().players[0].kicks, 1);
  EXPECT_EQ(g.last_events().kicker, 0);
  sstest::run(g, 20);
  EXPECT_EQ(g.ball(), (Cell{21, 11}));
}

TEST(Modes, EmulationDashesAndKicksStraightAhead) {
  ss::Config cfg = sstest::quiet_config();
  cfg.robocup_emulation = true;
  ss::Game g = sstest::one_player(cfg, {10, 10}, 0.0, {10, 10});
  g.command(0, Command::kick(90.0, 20.0, true));  // direction ignored: 5 cells east
  sstest::run(g, 10);
  EXPECT_EQ(g.ball(), (Cell{15, 10}));
  EXPECT_DOUBLE_EQ(g.facing(0), 0.0);
  g.command(0, Command::dash(-90.0, 20.0, true));
  g.tick();
  EXPECT_EQ(g.player_cell(0), (Cell{11, 10}));
}

TEST(Modes, NativeModeUsesDirectionAndFacesAfterCompletion) {
  ss::Game g = sstest::one_player(native(), {10, 10}, 0.0, {10, 10});
  g.command(0, Command::kick(90.0, 20.0, true));  // 5 cells south, then face south
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 90.0);
  sstest::run(g, 10);
  EXPECT_EQ(g.ball(), (Cell{10, 15}));
  g.command(0, Command::dash(-90.0, 40.0, true));  // relative to south: east, 2 cells
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 90.0);  // not yet complete
  g.tick();
  EXPECT_EQ(g.player_cell(0), (Cell{12, 10}));
  EXPECT_DOUBLE_EQ(g.facing(0), 0.0);
}

TEST(Goals, BallEnteringTheMouthScoresAndIsPutBackOnTheCentreLine) {
  ss::Config cfg = sstest::quiet_config();
  cfg.ball_start = ss::BallStart::RandomCentreLine;
  ss::Game g = sstest::one_player(cfg, {57, 15}, 0.0, {58, 14});
  g.command(0, Command::kick(0.0, 20.0));
  g.tick();
  g.tick();
  EXPECT_FALSE(g.last_events().goal);
  g.tick();  // (60, 14) -> (61, 14): inside the 7-row mouth 12..18
  EXPECT_TRUE(g.last_events().goal);
  EXPECT_EQ(g.last_events().goal_for, ss::Side::West);
  EXPECT_EQ(g.last_events().scorer, 0);
  EXPECT_EQ(g.stats().goals[0], 1);
  EXPECT_EQ(g.stats().players[0].goals, 1);
  EXPECT_EQ(g.ball().x, 30);
  EXPECT_FALSE(g.ball_touched());
  EXPECT_EQ(g.player_cell(0), (Cell{57, 15}));  // players stay unless reset_players_after_goal
  sstest::run(g, 10);
  EXPECT_EQ(g.ball().x, 30);  // the kick's remaining cells were cancelled
}

TEST(Goals, EndWallOutsideTheMouthIsABarrier) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {57, 11}, 0.0, {58, 11});
  g.command(0, Command::kick(0.0, 100.0));
  sstest::run(g, 30);
  EXPECT_EQ(g.ball(), (Cell{60, 11}));
  EXPECT_EQ(g.stats().goals[0], 0);
}

TEST(Goals, KickIntoOwnGoalCountsForTheOtherTeam) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {3, 15}, 180.0, {2, 15});
  g.command(0, Command::kick(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.stats().goals[1], 1);
  EXPECT_EQ(g.stats().players[0].own_goals, 1);
  EXPECT_EQ(g.stats().players[0].goals, 0);
}

TEST(Goals, ResetPlayersAfterGoalPutsThemBackInTheirHalf) {
  ss::Config cfg = sstest::quiet_config();
  cfg.reset_players_after_goal = ss::AfterGoal::Random;
  ss::Game g = sstest::one_player(cfg, {59, 15}, 0.0, {60, 15});
  g.command(0, Command::kick(0.0, 100.0));
  g.tick();
  EXPECT_TRUE(g.last_events().goal);
  EXPECT_LT(g.player_cell(0).x, 30);
  EXPECT_DOUBLE_EQ(g.facing(0), 0.0);
  EXPECT_EQ(g.ball(), (Cell{30, 15}));
}

TEST(Stats, MinimumBallToGoalDistanceIsEquation7Dist) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 10}, 0.0, {30, 15});
  EXPECT_DOUBLE_EQ(g.stats().min_ball_goal_distance[0], 31.0);  // (30,15) to East goal (61,15)
  g.place_ball({59, 15});
  g.place_player(0, {58, 15}, 0.0);
  g.command(0, Command::kick(0.0, 4.0));  // one cell
  sstest::run(g, 3);
  EXPECT_DOUBLE_EQ(g.stats().min_ball_goal_distance[0], 1.0);  // in the goal does not count
  const double d = g.config().distance_normaliser();
  EXPECT_DOUBLE_EQ(d, std::hypot(16.0, 62.0));
  EXPECT_NEAR(0.5 + 1.0 / (2 * d), 0.508, 0.001);  // thesis 7.6.1 bounds
  EXPECT_NEAR(0.5 + std::hypot(15.0, 31.0) / (2 * d), 0.769, 0.001);
}

TEST(Stats, IdlePlayerHasNotActed) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 10}, 0.0, {30, 15});
  g.command(0, Command::kick(0.0, 100.0));  // out of reach: no effect
  g.command(0, Command::turn(0.0));         // last command wins; a zero turn changes nothing
  sstest::run(g, 20);
  EXPECT_FALSE(g.stats().players[0].acted());
  g.command(0, Command::turn(5.0));
  g.tick();
  EXPECT_TRUE(g.stats().players[0].acted());
  EXPECT_EQ(g.stats().players[0].turns, 1);
}

}  // namespace

// The rcssserver-like keys of the calibrated configuration (simplesoccer/config/calibrated.yaml).
namespace rcss_like {

TEST(Calibrated, TheBallLeavingTheFieldEndsTheGameWhenAsked) {
  ss::Config cfg = native();
  cfg.ball_out_ends = true;
  ss::Game g = sstest::one_player(cfg, {5, 3}, -90.0, {5, 2});
  g.command(0, Command::kick(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_TRUE(g.over());
  EXPECT_EQ(g.end_reason(), ss::EndReason::BallOut);
  EXPECT_STREQ(ss::name(g.end_reason()), "ball_out");
}

// A player that dashed from (50, 15) to the ball and scored: where it stands after the goal.
Cell after_goal(ss::AfterGoal mode) {
  ss::Config cfg = sstest::quiet_config();
  cfg.reset_players_after_goal = mode;
  ss::Game g = sstest::one_player(cfg, {50, 15}, 0.0, {56, 15});
  g.command(0, Command::dash(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.player_cell(0), (Cell{55, 15}));
  g.command(0, Command::kick(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.stats().goals[0], 1);
  return g.player_cell(0);
}

TEST(Calibrated, AfterAGoalPlayersStayOrGoBackToTheCellsTheyStartedIn) {
  EXPECT_EQ(after_goal(ss::AfterGoal::Stay), (Cell{55, 15}));
  EXPECT_EQ(after_goal(ss::AfterGoal::StartCell), (Cell{50, 15}));
  EXPECT_LT(after_goal(ss::AfterGoal::Random).x, 30);
}

TEST(Calibrated, ACloseBallIsSeenBehindThePlayer) {
  ss::Config cfg = sstest::quiet_config();
  ss::Game g = sstest::one_player(cfg, {20, 15}, 0.0, {18, 15});
  EXPECT_FALSE(g.view(0).ball.visible);
  cfg.close_distance = 3.0;
  ss::Game h = sstest::one_player(cfg, {20, 15}, 0.0, {18, 15});
  EXPECT_TRUE(h.view(0).ball.visible);
  EXPECT_DOUBLE_EQ(h.view(0).ball.distance, 2.0);
  EXPECT_DOUBLE_EQ(std::abs(h.view(0).ball.direction), 180.0);
  h.place_ball({16, 15});
  EXPECT_FALSE(h.view(0).ball.visible);
}

TEST(Calibrated, ARunnerTurnsNoFartherThanTheLimitInTheNextTick) {
  ss::Config cfg = sstest::quiet_config();
  cfg.turn_limit_running = 60.0;
  ss::Game g = sstest::one_player(cfg, {20, 15}, 0.0, {50, 15});
  g.command(0, Command::turn(90.0));  // standing: in full
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 90.0);
  g.command(0, Command::dash(0.0, 100.0));
  g.tick();
  EXPECT_TRUE(g.ran(0));
  g.command(0, Command::turn(-90.0));  // right after a cell of running: 60 degrees
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 30.0);
  g.command(0, Command::turn(-30.0));  // it stood still that tick: in full again
  g.tick();
  EXPECT_DOUBLE_EQ(g.facing(0), 0.0);
}

TEST(Calibrated, DashSpeedByPowerRunsSlowerAtLowPowerAndKeepsItsProgressOverTurns) {
  ss::Config cfg = native();
  cfg.dash_speed_by_power = true;
  cfg.dash_cells_at_full_power = 1;
  ss::Game g = sstest::one_player(cfg, {20, 15}, 0.0, {50, 15});
  for (int t = 0; t < 8; ++t) {  // a dash at 25% every tick: a cell every fourth tick
    g.command(0, Command::dash(0.0, 25.0));
    g.tick();
  }
  EXPECT_EQ(g.player_cell(0), (Cell{22, 15}));
  for (int t = 0; t < 4; ++t) {  // at 50%, a turn between dashes: half a cell per dash
    g.command(0, t % 2 ? Command::turn(0.0) : Command::dash(0.0, 50.0));
    g.tick();
  }
  EXPECT_EQ(g.player_cell(0), (Cell{23, 15}));
}

TEST(Calibrated, AFastBallRollsSeveralCellsPerTickAndSlowsDown) {
  ss::Config cfg = native();
  cfg.kick_speed_at_full_power = 3.0;
  cfg.ball_decay = 0.5;
  ss::Game g = sstest::one_player(cfg, {20, 15}, 0.0, {21, 15});
  g.command(0, Command::kick(0.0, 100.0));  // 25 cells; 3, 1.5, 0.75, ... cells per tick
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{24, 15}));
  g.tick();  // 1.5: one cell, half a stride left
  EXPECT_EQ(g.ball(), (Cell{25, 15}));
  g.tick();  // 0.5 + 0.75: one more
  EXPECT_EQ(g.ball(), (Cell{26, 15}));
  sstest::run(g, 200);  // at the 0.1-cell floor it still covers its 25 cells
  EXPECT_EQ(g.ball(), (Cell{46, 15}));
}

// rcssserver's kick adds to the ball's velocity: a soft kick starts it slowly, a second adds to
// its roll, and the ball goes as far as its speed decays over. Without kick_adds_to_roll every
// kick leaves at full speed.
TEST(Calibrated, AKickAddsItsPowerToTheBallsRoll) {
  ss::Config cfg = native();
  cfg.kick_speed_at_full_power = 2.0;
  cfg.kick_cells_at_full_power = 40;  // 20 cells a unit of speed
  cfg.ball_decay = 0.95;
  cfg.kick_adds_to_roll = true;
  ss::Game g = sstest::one_player(cfg, {20, 15}, 0.0, {21, 15});
  g.command(0, Command::kick(0.0, 25.0));  // 0.5 cells a tick: a cell every second tick
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{21, 15}));
  g.command(0, Command::kick(0.0, 25.0));  // 0.475 + 0.5: about a cell a tick now
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{22, 15}));
  g.tick();
  EXPECT_EQ(g.ball(), (Cell{23, 15}));
  sstest::run(g, 300);  // 0.95 cells a tick at the second kick: 19 cells from there
  EXPECT_NEAR(g.ball().x, 21 + 19, 1);
  ss::Game full = sstest::one_player(native(), {20, 15}, 0.0, {21, 15});
  full.command(0, Command::kick(0.0, 25.0));
  full.tick();
  EXPECT_GT(full.ball().x, 21);  // the old kick: at full speed at once
}

}  // namespace rcss_like
