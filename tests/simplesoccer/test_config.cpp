// Loading and validating the YAML configuration.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "support.hpp"
#include "support/source_path.hpp"

namespace ss = simplesoccer;

namespace {

// The ConfigError message for `yaml`, or "" when it loads.
std::string error_of(const std::string& yaml) {
  try {
    ss::parse_config(yaml, "test.yaml");
  } catch (const ss::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ShippedDefaultsAreTheThesisChapter4Setting) {
  const ss::Config c = ss::load_config(test_support::source_path("simplesoccer/config/default.yaml"));
  EXPECT_EQ(c.length, 61);
  EXPECT_EQ(c.width, 31);
  EXPECT_EQ(c.goal_width, 7);
  EXPECT_DOUBLE_EQ(c.view_angle, 135.0);
  EXPECT_DOUBLE_EQ(c.view_length, 15.0);
  EXPECT_EQ(c.tick_limit, 1000);
  EXPECT_EQ(c.inactivity_ticks, 100);
  EXPECT_EQ(c.goal_target, 10);
  EXPECT_FALSE(c.robocup_emulation);
  EXPECT_EQ(c.ball_start, ss::BallStart::RandomCentreLine);
  EXPECT_EQ(c.kick_off, ss::Side::West);
  const ss::Config embedded = ss::default_config();
  EXPECT_EQ(embedded.kick_cells_at_full_power, c.kick_cells_at_full_power);
  EXPECT_DOUBLE_EQ(embedded.kickable_distance, c.kickable_distance);
}

TEST(Config, Chapter6IsNativeWithNarrowVision) {
  const ss::Config c = ss::load_config(test_support::source_path("simplesoccer/config/chapter6.yaml"));
  EXPECT_FALSE(c.robocup_emulation);
  EXPECT_DOUBLE_EQ(c.view_angle, 90.0);
  EXPECT_DOUBLE_EQ(c.view_length, 5.0);
  EXPECT_EQ(c.goal_target, 0);
}

TEST(Config, TheCalibratedConfigurationCopiesRcssserver) {
  const ss::Config c = ss::load_config(test_support::source_path("simplesoccer/config/calibrated.yaml"));
  EXPECT_EQ(c.length, 105);  // one-metre cells
  EXPECT_EQ(c.width, 69);
  EXPECT_TRUE(c.robocup_emulation);
  EXPECT_TRUE(c.dash_speed_by_power);
  EXPECT_TRUE(c.ball_out_ends);
  EXPECT_EQ(c.ball_start, ss::BallStart::CentreSpot);
  EXPECT_EQ(c.reset_players_after_goal, ss::AfterGoal::StartCell);
  EXPECT_DOUBLE_EQ(c.view_angle, 120.0);  // rcssserver's normal view with synch_see
  EXPECT_GT(c.view_length, 125.0);        // the whole pitch
  EXPECT_NEAR(c.tick_limit, 1200, 30);    // a tick is about a cycle
}

TEST(Config, MissingKeysKeepDefaultsAndEmptyTextIsAllDefaults) {
  EXPECT_EQ(ss::parse_config("", "empty.yaml").length, 61);
  const ss::Config c = ss::parse_config("game:\n  tick_limit: 20\n  kick_off: east\n", "t.yaml");
  EXPECT_EQ(c.tick_limit, 20);
  EXPECT_EQ(c.kick_off, ss::Side::East);
  EXPECT_EQ(c.inactivity_ticks, 100);
}

TEST(Config, UnknownKeysAreNamedWithTheirLine) {
  const std::string e = error_of("game:\n  tick_limit: 20\n  tick_limt: 30\n");
  EXPECT_NE(e.find("test.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("game.tick_limt"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(error_of("physics:\n  g: 9.8\n").find("physics: unknown key"), std::string::npos);
}

TEST(Config, WrongTypesAreNamed) {
  std::string e = error_of("vision:\n  angle: wide\n");
  EXPECT_NE(e.find("test.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("vision.angle: expected a number"), std::string::npos) << e;
  e = error_of("field:\n  length: 61.5\n");
  EXPECT_NE(e.find("field.length: expected an integer"), std::string::npos) << e;
  e = error_of("actions:\n  robocup_emulation: maybe\n");
  EXPECT_NE(e.find("actions.robocup_emulation: expected true or false"), std::string::npos) << e;
  e = error_of("vision: 3\n");
  EXPECT_NE(e.find("vision: expected a mapping"), std::string::npos) << e;
  e = error_of("game:\n  tick_limit: [1, 2]\n");
  EXPECT_NE(e.find("game.tick_limit: expected an integer"), std::string::npos) << e;
}

TEST(Config, OutOfRangeValuesAreNamed) {
  EXPECT_NE(error_of("vision:\n  angle: 180\n").find("vision.angle: must be in (0, 180)"), std::string::npos);
  EXPECT_NE(error_of("vision:\n  length: 0\n").find("vision.length"), std::string::npos);
  EXPECT_NE(error_of("game:\n  tick_limit: 0\n").find("game.tick_limit: must be an integer in [1,"),
            std::string::npos);
  EXPECT_NE(error_of("actions:\n  kickable_distance: -1\n").find("actions.kickable_distance"),
            std::string::npos);
  EXPECT_NE(error_of("field:\n  length: 60\n").find("field.length: must be odd"), std::string::npos);
  EXPECT_NE(error_of("field:\n  goal_width: 33\n").find("field.goal_width"), std::string::npos);
  EXPECT_NE(error_of("field:\n  centre_circle_radius: 40\n").find("field.centre_circle_radius"),
            std::string::npos);
  EXPECT_NE(error_of("actions:\n  ball_decay: 1.5\n").find("actions.ball_decay: must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("actions:\n  turn_limit_running: 200\n").find("actions.turn_limit_running"),
            std::string::npos);
  EXPECT_NE(error_of("game:\n  reset_players_after_goal: maybe\n")
                .find("game.reset_players_after_goal: must be one of false, true, start, got 'maybe'"),
            std::string::npos);
  const std::string e = error_of("game:\n  kick_off: north\n");
  EXPECT_NE(e.find("game.kick_off: must be one of west, east, got 'north'"), std::string::npos) << e;
}

TEST(Config, FileAndSyntaxErrorsNameTheFile) {
  try {
    ss::load_config("no-such-folder/sim.yaml");
    FAIL();
  } catch (const ss::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder/sim.yaml"), std::string::npos);
  }
  const std::string e = error_of("game:\n  tick_limit: [1\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

TEST(Config, GameRejectsAnInvalidConfigBuiltInCode) {
  ss::Config c = ss::default_config();
  c.width = 30;
  EXPECT_THROW(ss::Game(c, 1, 0, 1), ss::ConfigError);
}

}  // namespace

namespace {

// A rule file's profile records its world with emit_config: every shipped configuration, and
// one with every key away from its default, reads back as the same Config.
TEST(Config, EveryKeyIsWrittenOutAndReadsBackTheSame) {
  std::vector<ss::Config> configs;
  for (const char* name : {"default", "chapter6", "long-view", "calibrated"})
    configs.push_back(
        ss::load_config(test_support::source_path(std::string("simplesoccer/config/") + name + ".yaml")));
  ss::Config odd;
  odd.length = 41;
  odd.width = 21;
  odd.goal_width = 5;
  odd.centre_circle_radius = 3.25;
  odd.view_angle = 0.1;
  odd.view_length = 7.123456789012345;
  odd.close_distance = 1e-5;
  odd.kickable_distance = 1.1;
  odd.dash_cells_at_full_power = 3;
  odd.kick_cells_at_full_power = 12;
  odd.kick_speed_at_full_power = 2.5;
  odd.ball_decay = 0.94;
  odd.dash_speed_by_power = true;
  odd.kick_adds_to_roll = true;
  odd.robocup_emulation = true;
  odd.turn_limit_running = 45;
  odd.tick_limit = 1200;
  odd.inactivity_ticks = 0;
  odd.goal_target = 0;
  odd.kick_off = ss::Side::East;
  odd.ball_start = ss::BallStart::CentreSpot;
  odd.reset_players_after_goal = ss::AfterGoal::StartCell;
  odd.ball_out_ends = true;
  configs.push_back(odd);
  for (const ss::Config& c : configs) {
    YAML::Emitter out;
    ss::emit_config(out, c);
    ASSERT_TRUE(out.good()) << out.GetLastError();
    EXPECT_EQ(ss::parse_config(out.c_str(), "emitted.yaml"), c) << out.c_str();
    EXPECT_EQ(ss::read_config(YAML::Load(out.c_str()), "emitted.yaml", "simulator."), c) << out.c_str();
    EXPECT_EQ(ss::config_values(c).size(), c.kick_adds_to_roll ? 23u : 22u);  // written only when set
  }
  EXPECT_NE(ss::config_values(odd), ss::config_values(ss::Config{}));
  // Errors inside another document name its keys with the prefix.
  try {
    ss::read_config(YAML::Load("vision: {angle: 200}"), "t.rules", "simulator.");
    ADD_FAILURE() << "no error";
  } catch (const ss::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.rules:1:17: simulator.vision.angle: must be in"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
