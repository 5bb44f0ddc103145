// Measuring rcssserver as the offline trainer sees it (trainer calibrate): the distances,
// speeds, reach and view that a calibrated SimpleSoccer copies. Each figure comes from scripted
// cycles on a pitch of our own: the trainer places the player and the ball, the player sends
// fixed commands, and the trainer's see_global gives the true positions.
#pragma once

#include <atomic>
#include <functional>
#include <string_view>
#include <vector>

#include "robocup/pitch.hpp"

namespace robocup {

struct PowerReading {
  double power = 0;   // percent
  double metres = 0;  // one dash from rest until the player stops; one kick until the ball stops
  double speed = 0;   // dash: metres per cycle when dashing every cycle; kick: the ball's first step
};

struct Calibration {
  double run_speed = 0;  // metres per cycle, dashing at full power every cycle
  std::vector<PowerReading> dash;
  std::vector<PowerReading> kick;  // the ball straight ahead, mean over kickable distances
  double ball_decay = 0;           // the ratio of a rolling ball's successive steps
  double kickable_distance = 0;    // metres: the farthest ball straight ahead a kick moves
  double view_half_angle = 0;      // degrees: the widest direction at which the ball is seen
  double view_range = 0;           // metres: the farthest ball seen straight ahead (of those tried)
  bool view_unlimited = false;     // seen at the farthest distance tried (100 m)
  double close_distance = 0;       // metres: a ball behind the player is still perceived this close
  double turn_at_rest = 0;         // degrees the body turns for (turn 90) standing still
  double turn_running = 0;         // ... right after a cycle of dashing at full power
  double goal_width = 0;           // metres: twice the farthest offset at which a shot counts
  long long cycles = 0;            // server cycles the measurements took
};

// The powers `dash` and `kick` are measured at: the centres of the shipped power sets.
inline constexpr double kCalibrationPowers[] = {20, 35, 50, 65, 80, 100};

// Runs every measurement on one pitch started from `settings`; throws PitchFailure or Interrupted.
// `measured` hears each of the five measurements as it ends (for a progress line).
Calibration calibrate(const PitchSettings& settings, const std::atomic<bool>& stop,
                      const std::function<void(std::string_view name)>& measured = {});

}  // namespace robocup
