// Kick-off rule, blocking, trial set-up, game ends and determinism.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "simplesoccer/replay.hpp"
#include "simplesoccer/scripted.hpp"
#include "support.hpp"

namespace ss = simplesoccer;
using ss::Cell;
using ss::Command;

namespace {

TEST(KickOff, OnlyTheKickingOffTeamMayEnterTheCentreCircleUntilTheBallIsTouched) {
  ss::Game g(sstest::quiet_config(), 1, 1, 5);  // West kicks off; circle radius 5 around (30, 15)
  ASSERT_EQ(g.kick_off_team(), ss::Side::West);
  g.place_player(0, {24, 15}, 0.0);
  g.place_player(1, {36, 15}, 180.0);
  g.place_ball({30, 15});
  g.command(0, Command::dash(0.0, 100.0));
  g.command(1, Command::dash(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.player_cell(0), (Cell{29, 15}));  // West walks in
  EXPECT_EQ(g.player_cell(1), (Cell{36, 15}));  // East is held at the circle
  g.command(0, Command::kick(0.0, 20.0));       // the ball is touched
  g.tick();
  EXPECT_TRUE(g.ball_touched());
  g.command(1, Command::dash(0.0, 20.0));
  g.tick();
  EXPECT_EQ(g.player_cell(1), (Cell{35, 15}));
}

TEST(KickOff, TheConcedingTeamKicksOffAfterAGoal) {
  ss::Game g(sstest::quiet_config(), 1, 1, 5);
  g.place_player(0, {59, 15}, 0.0);
  g.place_player(1, {40, 3}, 180.0);
  g.place_ball({60, 15});
  g.command(0, Command::kick(0.0, 100.0));
  g.tick();
  ASSERT_TRUE(g.last_events().goal);
  EXPECT_EQ(g.kick_off_team(), ss::Side::East);
  g.place_player(0, {24, 15}, 0.0);
  g.command(0, Command::dash(0.0, 100.0));
  sstest::run(g, 5);
  EXPECT_EQ(g.player_cell(0), (Cell{24, 15}));  // now West is held out
}

TEST(Blocking, APlayerCannotMoveIntoAnOccupiedCellAndItsDashEnds) {
  ss::Game g(sstest::quiet_config(), 1, 1, 5);
  g.place_player(0, {10, 15}, 0.0);
  g.place_player(1, {11, 15}, 90.0);
  g.command(0, Command::dash(0.0, 100.0));
  g.command(1, Command::dash(0.0, 20.0));  // player 1 moves away after player 0 tried
  g.tick();
  EXPECT_EQ(g.player_cell(0), (Cell{10, 15}));
  EXPECT_EQ(g.player_cell(1), (Cell{11, 16}));
  sstest::run(g, 5);
  EXPECT_EQ(g.player_cell(0), (Cell{10, 15}));  // the blocked dash does not resume
}

TEST(Blocking, PlayersMoveInIdOrderSoOneCanFollowAnother) {
  ss::Game g(sstest::quiet_config(), 2, 0, 5);
  g.place_player(0, {11, 15}, 0.0);
  g.place_player(1, {10, 15}, 0.0);
  g.command(0, Command::dash(0.0, 20.0));
  g.command(1, Command::dash(0.0, 20.0));
  g.tick();
  EXPECT_EQ(g.player_cell(0), (Cell{12, 15}));
  EXPECT_EQ(g.player_cell(1), (Cell{11, 15}));
}

TEST(Blocking, TheBallSharesCellsWithPlayers) {
  ss::Game g = sstest::one_player(sstest::quiet_config(), {10, 15}, 0.0, {11, 15});
  g.command(0, Command::dash(0.0, 20.0));
  g.tick();
  EXPECT_EQ(g.player_cell(0), g.ball());
  EXPECT_TRUE(g.kickable(0));
}

TEST(Trial, PlayersStartInTheirOwnHalfFacingTheGoalTheyAttack) {
  const ss::Config cfg = ss::default_config();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const ss::Game g(cfg, 11, 11, seed);
    std::set<std::pair<int, int>> cells;
    for (int p = 0; p < g.player_count(); ++p) {
      const Cell c = g.player_cell(p);
      cells.insert({c.x, c.y});
      ASSERT_TRUE(g.on_field(c));
      if (g.team(p) == ss::Side::West) {
        EXPECT_LT(c.x, 30);
        EXPECT_DOUBLE_EQ(g.facing(p), 0.0);
      } else {
        EXPECT_GT(c.x, 30);
        EXPECT_DOUBLE_EQ(g.facing(p), 180.0);
        EXPECT_FALSE(g.in_centre_circle(c));  // West kicks off
      }
    }
    EXPECT_EQ(cells.size(), 22U);
    EXPECT_EQ(g.ball().x, 30);
    EXPECT_TRUE(g.on_field(g.ball()));
  }
}

TEST(Trial, BallStartCoversTheWholeCentreLine) {
  std::set<int> rows;
  for (std::uint64_t seed = 1; seed <= 500; ++seed)
    rows.insert(ss::Game(ss::default_config(), 1, 0, seed).ball().y);
  EXPECT_EQ(rows.size(), 31U);
}

TEST(Trial, TeamSizesAreChecked) {
  const ss::Config cfg = ss::default_config();
  EXPECT_THROW(ss::Game(cfg, 12, 0, 1), std::invalid_argument);
  EXPECT_THROW(ss::Game(cfg, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(ss::Game(cfg, -1, 3, 1), std::invalid_argument);
  EXPECT_NO_THROW(ss::Game(cfg, 0, 11, 1));
}

TEST(Ending, TickLimit) {
  ss::Config cfg = sstest::quiet_config();
  cfg.tick_limit = 50;
  ss::Game g(cfg, 1, 0, 1);
  for (int i = 0; i < 49; ++i) {
    g.command(0, Command::turn(10.0));
    g.tick();
  }
  EXPECT_FALSE(g.over());
  g.tick();
  EXPECT_EQ(g.end_reason(), ss::EndReason::TickLimit);
  g.tick();  // ticking a finished game does nothing
  EXPECT_EQ(g.tick_count(), 50);
}

TEST(Ending, InactivityCountsTicksWithoutMoveTurnOrKick) {
  ss::Config cfg = sstest::quiet_config();
  cfg.inactivity_ticks = 100;
  ss::Game g(cfg, 1, 0, 1);
  sstest::run(g, 60);
  g.command(0, Command::turn(30.0));  // activity resets the count
  g.tick();
  sstest::run(g, 99);
  EXPECT_FALSE(g.over());
  g.tick();
  EXPECT_EQ(g.end_reason(), ss::EndReason::Inactivity);
  EXPECT_EQ(g.tick_count(), 161);
}

TEST(Ending, GoalTarget) {
  ss::Config cfg = sstest::quiet_config();
  cfg.goal_target = 2;
  ss::Game g = sstest::one_player(cfg, {59, 15}, 0.0, {60, 15});
  g.command(0, Command::kick(0.0, 100.0));
  g.tick();
  EXPECT_FALSE(g.over());
  g.place_ball({60, 15});
  g.command(0, Command::kick(0.0, 100.0));
  g.tick();
  EXPECT_EQ(g.end_reason(), ss::EndReason::GoalTarget);
  EXPECT_EQ(g.stats().goals[0], 2);
}

std::string replay_text(const ss::Config& cfg, int west, int east, std::uint64_t seed) {
  std::ostringstream out;
  ss::write_replay(out, ss::play_demo(cfg, west, east, seed));
  return out.str();
}

TEST(Determinism, SameSeedSameGameDifferentSeedDifferentGame) {
  const ss::Config cfg = ss::default_config();
  EXPECT_EQ(replay_text(cfg, 3, 2, 42), replay_text(cfg, 3, 2, 42));
  EXPECT_NE(replay_text(cfg, 3, 2, 42), replay_text(cfg, 3, 2, 43));
}

TEST(Determinism, ResetReproducesAFreshGame) {
  ss::Game a(ss::default_config(), 2, 2, 9);
  ss::BallChasers chasers(a);
  for (int i = 0; i < 300; ++i) {
    chasers.command(a);
    a.tick();
  }
  a.reset(11);
  const ss::Game b(ss::default_config(), 2, 2, 11);
  for (int p = 0; p < 4; ++p) EXPECT_EQ(a.player_cell(p), b.player_cell(p));
  EXPECT_EQ(a.ball(), b.ball());
  EXPECT_EQ(a.tick_count(), 0);
  EXPECT_EQ(a.stats().kicks[0], 0);
}

// The helpers give every value in range and no others, and the same numbers on every platform
// (pinned: mt19937_64 is fully specified by the standard and the helpers are ours).
TEST(Determinism, RandomHelpersArePortable) {
  ss::Rng rng(2024);
  std::set<int> seen;
  for (int i = 0; i < 2000; ++i) {
    const int v = ss::uniform_int(rng, -3, 4);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 4);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 8U);
  ss::Rng pinned(1);
  EXPECT_EQ(ss::uniform_int(pinned, 0, 30), 18);
  EXPECT_EQ(ss::uniform_int(pinned, 0, 1000000), 259025);
  EXPECT_DOUBLE_EQ(ss::uniform_unit(pinned), 0.45121490384453811);
}

TEST(Scripted, BallChaserScoresInTheDefaultTrial) {
  int goals = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ss::Replay r = ss::play_demo(ss::default_config(), 1, 0, seed);
    goals += r.frames.back().score[0];
  }
  EXPECT_GT(goals, 10);
}

}  // namespace
