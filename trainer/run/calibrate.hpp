// `trainer calibrate`: measures a live rcssserver (robocup/calibration.hpp) and writes the
// SimpleSoccer configuration that copies it, each value commented with its measurement. A cell
// is one metre, so the RoboCup membership functions serve both worlds; a tick is the time a
// full-power runner takes to cross one cell, so that one tick is one server cycle at rcssserver's
// default speed.
#pragma once

#include <string>

#include "rcss/isolation.hpp"
#include "robocup/calibration.hpp"

namespace run {

struct CalibrateOptions {
  std::string config;          // experiment YAML: the server, its options and Table 8's episode rules
  std::string server_options;  // options file instead of the experiment's
  std::string out;             // the SimpleSoccer configuration written
  rcss::Isolation isolation = rcss::Isolation::Preferred;
};

struct EpisodeShape {  // what the configuration takes from the experiment, not the server
  int max_cycles = 1200, idle_cycles = 100, target_goals = 10;
  bool ball_out_ends = true;
  bool directional = false;  // the player dashes and kicks in a skill's direction
};

// The configuration's YAML text for measurements `c`; `source` names the server measured.
std::string calibrated_config(const robocup::Calibration& c, const EpisodeShape& shape,
                              const std::string& source);

// Measures, writes `out`, prints a summary; returns the measurements.
robocup::Calibration calibrate(const CalibrateOptions& options);

}  // namespace run
