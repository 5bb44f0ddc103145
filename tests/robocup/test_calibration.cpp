// trainer calibrate: the measurements of a live rcssserver (they run when RCSSSERVER is set) and
// the SimpleSoccer configuration written from them (no server needed).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <atomic>

#include "robocup/calibration.hpp"
#include "run/calibrate.hpp"
#include "simplesoccer/config.hpp"
#include "support/live_server.hpp"
#include "support/yaml_strings.hpp"

namespace {

robocup::Calibration typical() {
  robocup::Calibration c;
  c.run_speed = 1.25;  // a faster server: a tick is 0.8 cycles
  for (const double p : robocup::kCalibrationPowers) {
    c.dash.push_back({p, p / 100, p / 80});
    c.kick.push_back({p, 0.4 * p, 0.025 * p});
  }
  c.ball_decay = 0.94;
  c.kickable_distance = 1.075;
  c.view_half_angle = 60;
  c.view_unlimited = true;
  c.view_range = 100;
  c.close_distance = 3;
  c.turn_at_rest = 90;
  c.turn_running = 60;
  c.goal_width = 14.1;
  return c;
}

TEST(Calibrate, TheConfigurationCopiesTheMeasurementsInCellsOfAMetre) {
  const std::string yaml = run::calibrated_config(typical(), {1200, 100, 10, true, false}, "a test server");
  const simplesoccer::Config c = simplesoccer::parse_config(yaml, "calibrated");
  EXPECT_EQ(c.length, 105);
  EXPECT_EQ(c.width, 69);       // 68 m rounded up to odd
  EXPECT_EQ(c.goal_width, 15);  // 14.1 m rounded up to odd
  EXPECT_DOUBLE_EQ(c.view_angle, 120);
  EXPECT_DOUBLE_EQ(c.view_length, 171);  // the 120-degree cone out to the 125 m diagonal
  EXPECT_DOUBLE_EQ(c.close_distance, 3);
  EXPECT_DOUBLE_EQ(c.kickable_distance, 1.075);
  EXPECT_EQ(c.kick_cells_at_full_power, 40);
  EXPECT_NEAR(c.kick_speed_at_full_power, 2.5 / 1.25, 1e-3);  // metres per cycle into cells per tick
  EXPECT_DOUBLE_EQ(c.turn_limit_running, 60);
  EXPECT_TRUE(c.dash_speed_by_power);
  EXPECT_TRUE(c.robocup_emulation);
  EXPECT_EQ(c.tick_limit, 1500);  // 1200 cycles of 1.25 ticks
  EXPECT_EQ(c.inactivity_ticks, 125);
  EXPECT_TRUE(c.ball_out_ends);
  EXPECT_EQ(c.reset_players_after_goal, simplesoccer::AfterGoal::StartCell);
  EXPECT_NE(yaml.find("a test server"), std::string::npos);
}

// Written by YAML::Emitter, the measurements as comments beside the values they explain and
// after them: whatever the source holds (YAML syntax, a line break) stays in a comment.
TEST(Calibrate, TheMeasurementsAreCommentsAndTheSourceStaysInOne) {
  const std::string plain = run::calibrated_config(typical(), {}, "x");
  EXPECT_NE(plain.find("  kickable_distance: 1.075  # measured: the farthest ball"), std::string::npos)
      << plain;
  EXPECT_NE(plain.find("\n# one kick (distance the ball rolls, first step), the ball straight ahead:\n"
                       "#   power 20: 8.00 m, first step 0.500 m/cycle\n"),
            std::string::npos)
      << plain;
  EXPECT_TRUE(plain.ends_with("\n#   power 100: 40.00 m, first step 2.500 m/cycle\n")) << plain;
  for (const std::string& s : test_support::kYamlHostileStrings) {
    const std::string yaml = run::calibrated_config(typical(), {}, "rcssserver with the options of " + s);
    EXPECT_EQ(YAML::Dump(YAML::Load(yaml)), YAML::Dump(YAML::Load(plain))) << yaml;
  }
}

TEST(Calibrate, ALimitedViewGivesADiamondToItsRange) {
  robocup::Calibration c = typical();
  c.view_unlimited = false;
  c.view_range = 40;
  c.view_half_angle = 45;
  const simplesoccer::Config s = simplesoccer::parse_config(run::calibrated_config(c, {}, "x"), "calibrated");
  EXPECT_DOUBLE_EQ(s.view_angle, 90);
  EXPECT_DOUBLE_EQ(s.view_length, 57);  // 40 * sqrt(2), rounded up
}

TEST(Calibrate, Rcssserver19MeasuresAsItsParametersSay) {
  FS_REQUIRE_LIVE_SERVER(binary);
  robocup::PitchSettings s;
  s.server = {binary, test_support::training_options()};
  const std::atomic<bool> stop{false};
  const robocup::Calibration c = robocup::calibrate(s, stop);
  // player_decay 0.4 and dash_power_rate 0.006: 1 m per cycle at full power; the server's noise
  // moves each figure a little.
  EXPECT_NEAR(c.run_speed, 1.0, 0.05);
  EXPECT_NEAR(c.dash.front().speed, 0.2, 0.03);
  EXPECT_NEAR(c.kickable_distance, 1.085, 0.03);  // kickable_margin 0.7 + player 0.3 + ball 0.085
  EXPECT_NEAR(c.ball_decay, 0.94, 0.01);
  EXPECT_GT(c.kick.back().metres, 30);  // kick_power_rate 0.027: at most 2.7 m per cycle
  EXPECT_LT(c.kick.back().metres, 45);
  EXPECT_LT(c.kick.front().metres, c.kick.back().metres / 3);
  EXPECT_DOUBLE_EQ(c.view_half_angle, 60);  // 90 degrees * 4/3 with synch_see
  EXPECT_TRUE(c.view_unlimited);
  EXPECT_NEAR(c.close_distance, 3.0, 0.3);  // visible_distance
  EXPECT_NEAR(c.turn_at_rest, 90, 12);
  EXPECT_LT(c.turn_running, 75);  // inertia_moment 5
  EXPECT_NEAR(c.goal_width, 14.02, 0.6);
}

}  // namespace
