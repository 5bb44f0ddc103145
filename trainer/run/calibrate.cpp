#include "run/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"
#include "cli/progress.hpp"
#include "experiment/experiment.hpp"
#include "rcss/interrupt.hpp"
#include "rcss/server.hpp"
#include "robocup/evaluator.hpp"
#include "run_folder/files.hpp"
#include "simplesoccer/config.hpp"

namespace run {
namespace {

// rcssserver's pitch, fixed in the server: 105 x 68 m, a centre circle of 9.15 m.
constexpr double kPitchLength = 105, kPitchWidth = 68, kCentreCircle = 9.15;

// The grid's extents are odd, so that the centre line and the goal mouth have a middle cell.
int odd_at_least(double x) { return std::max(1, 2 * static_cast<int>(std::ceil((x - 1) / 2 - 1e-9)) + 1); }

std::string fixed(double v, int digits) { return brain::format_number(v, digits, brain::Notation::Fixed); }

// One `key: value  # comment` of the configuration: the comment says where the value came from.
void line(YAML::Emitter& y, const char* key, const std::string& value, const std::string& comment) {
  y << YAML::Key << key << YAML::Value << value << YAML::Comment(comment);
}

std::string readings(const std::vector<robocup::PowerReading>& rs, const char* speed_name) {
  std::string s;
  for (const robocup::PowerReading& r : rs)
    s += "\n  power " + fixed(r.power, 0) + ": " + fixed(r.metres, 2) + " m, " + speed_name + " " +
         fixed(r.speed, 3) + " m/cycle";
  return s;
}

}  // namespace

std::string calibrated_config(const robocup::Calibration& c, const EpisodeShape& shape,
                              const std::string& source) {
  const double ticks_per_cycle = c.run_speed;  // a cell is a metre; a tick, one cell of running
  const auto ticks = [&](int cycles) {
    return std::to_string(std::max(1, static_cast<int>(std::lround(cycles * ticks_per_cycle))));
  };
  const auto odd = [](double x) { return std::to_string(odd_at_least(x)); };
  const auto word = [](bool b) { return std::string(b ? "true" : "false"); };
  const double diagonal = std::hypot(kPitchLength, kPitchWidth);
  const double seen_to = c.view_unlimited ? diagonal : c.view_range;
  const double h = c.view_half_angle * std::numbers::pi / 180;
  // The view diamond holds the whole cone out to `seen_to`: its far sides pass the cone's corners.
  const double view_length = std::ceil(seen_to * (std::cos(h) + std::sin(h)));
  // The readings are at kCalibrationPowers: 50 third, 100 last.
  const double dash100 = c.dash.back().metres, kick100 = c.kick.back().metres;
  YAML::Emitter y;
  y << YAML::Comment(
      "SimpleSoccer calibrated to rcssserver, written by `trainer calibrate` from " +
      std::to_string(c.cycles) + " cycles of scripted play\non " + source +
      ". A cell is one metre, so the RoboCup membership functions (metres) serve both\n"
      "worlds; a tick is the time a full-power runner takes to cross one cell (" +
      fixed(c.run_speed, 3) +
      " m per cycle measured).\nRun `trainer calibrate --out FILE` again to re-measure, e.g. for "
      "another server version or options.");
  y << YAML::BeginMap;
  y << YAML::Key << "field" << YAML::Value << YAML::BeginMap;
  line(y, "length", odd(kPitchLength), "rcssserver's pitch is 105 x 68 m (fixed in the server)");
  line(y, "width", odd(kPitchWidth), "68 m, rounded up to an odd number of one-metre rows");
  line(y, "goal_width", odd(c.goal_width),
       "measured: rolled shots count up to " + fixed(c.goal_width / 2, 3) + " m off the centre (" +
           fixed(c.goal_width, 2) + " m, rounded up to odd)");
  line(y, "centre_circle_radius", fixed(kCentreCircle, 2), "rcssserver's 9.15 m");
  y << YAML::EndMap;
  y << YAML::Key << "vision" << YAML::Value << YAML::BeginMap;
  line(y, "angle", fixed(2 * c.view_half_angle, 1),
       "measured: a ball 10 m away is seen up to " + fixed(c.view_half_angle, 1) + " degrees either side");
  line(y, "length", fixed(view_length, 0),
       c.view_unlimited ? "measured: seen 100 m straight ahead (the farthest tried), so the diamond holds "
                          "the cone out to the pitch's " +
                              fixed(diagonal, 1) + " m diagonal"
                        : "measured: seen up to " + fixed(c.view_range, 0) + " m straight ahead");
  line(y, "close_distance", fixed(c.close_distance, 2),
       "measured: a ball behind the player is still perceived this close");
  y << YAML::EndMap;
  y << YAML::Key << "actions" << YAML::Value << YAML::BeginMap;
  line(y, "kickable_distance", fixed(c.kickable_distance, 3),
       "measured: the farthest ball straight ahead that a kick moves, in metres");
  line(y, "dash_cells_at_full_power", std::to_string(std::max(1, static_cast<int>(std::lround(dash100)))),
       "measured: one dash 100 from rest carries the player " + fixed(dash100, 2) + " m");
  line(y, "kick_cells_at_full_power", std::to_string(static_cast<int>(std::lround(kick100))),
       "measured: a kick 100 rolls the ball " + fixed(kick100, 1) + " m (mean over the kickable range)");
  // Per tick, where a tick is 1 / run_speed cycles.
  const double kick_speed = c.kick.back().speed / ticks_per_cycle;
  const double decay = std::pow(c.ball_decay, 1 / ticks_per_cycle);
  line(y, "kick_speed_at_full_power", fixed(kick_speed, 3),
       "measured: a kick 100's first step, " + fixed(c.kick.back().speed, 3) + " m per cycle");
  line(y, "ball_decay", fixed(decay, 3),
       "measured: the rolling ball keeps " + fixed(c.ball_decay, 3) + " of its speed each cycle");
  line(y, "dash_speed_by_power", "true",
       "measured: dashing every cycle at power 50 runs " + fixed(c.dash[2].speed, 3) +
           " m per cycle, at 100 " + fixed(c.run_speed, 3));
  line(y, "robocup_emulation", word(!shape.directional),
       shape.directional ? "the player dashes and kicks in a skill's direction (directional: true)"
                         : "the player's dash and kick go straight ahead, as on rcssserver");
  line(y, "turn_limit_running", fixed(c.turn_running, 1),
       "measured: (turn 180) turns a player this far right after dashing ((turn 90) at rest: " +
           fixed(c.turn_at_rest, 1) + ")");
  y << YAML::EndMap;
  y << YAML::Key << "game" << YAML::Value << YAML::BeginMap;
  line(y, "tick_limit", ticks(shape.max_cycles),
       "the experiment's " + std::to_string(shape.max_cycles) + " cycles");
  line(y, "inactivity_ticks", ticks(shape.idle_cycles),
       "the experiment's " + std::to_string(shape.idle_cycles) + " idle cycles");
  line(y, "goal_target", std::to_string(shape.target_goals), "the experiment's target goals");
  line(y, "ball_start", "centre_spot", "our RoboCup episodes place the ball on the centre spot");
  line(y, "reset_players_after_goal", "start", "... and the player back on its start spot after a goal");
  line(y, "ball_out_ends", word(shape.ball_out_ends),
       shape.ball_out_ends ? "the ball leaving the field ends the episode (Table 8)"
                           : "play goes on when the ball leaves the field");
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Newline
    << YAML::Comment(
           "Measured, by power (SimpleSoccer scales dash speed and kick distance with power in proportion;\n"
           "a kick's ball starts at the full kick's first step whatever the power):\n"
           "one dash from rest (distance until the player stops; speed when dashing every cycle):" +
           readings(c.dash, "speed") +
           "\none kick (distance the ball rolls, first step), the ball straight ahead:" +
           readings(c.kick, "first step"));
  const std::string text = brain::emitted_text(y);
  simplesoccer::parse_config(text, "the calibrated configuration");  // what we write must load
  return text;
}

robocup::Calibration calibrate(const CalibrateOptions& o) {
  robocup::isolate_servers(o.isolation);
  experiment::Experiment e =
      o.config.empty() ? experiment::default_experiment() : experiment::load_experiment(o.config);
  experiment::set_environment(e, brain::Environment::RoboCup);
  std::string options_source = o.config.empty() ? "server-configs/training.options" : o.config;
  if (!o.server_options.empty()) {
    e.robocup.options_text = brain::read_text_file(o.server_options, "server options file");
    robocup::require_referee(rcss::parse_options(e.robocup.options_text, o.server_options), o.server_options);
    options_source = o.server_options;
  }
  // Refused before any server starts: options it cannot measure with, an --out it cannot write.
  robocup::require_synch_mode(rcss::parse_options(e.robocup.options_text, options_source), options_source);
  run_folder::check_writable(o.out);
  const robocup::RoboCupSetup setup = experiment::robocup_setup(e, 1);
  rcss::catch_interrupts();
  robocup::Calibration c;
  {
    cli::Progress progress("measurements", 5);
    c = robocup::calibrate(setup.pitch, rcss::stop_requested(), [&](std::string_view name) {
      progress.advance(1, std::string(name) + " measured");
    });
  }
  const robocup::EpisodeRules& r = e.robocup.rules;
  const EpisodeShape shape{r.max_cycles, r.idle_cycles, r.target_goals, r.ball_out_ends,
                           e.setup.player.directional};
  const std::string source =
      rcss::server_version(setup.pitch.server.binary) + " with the options of " + options_source;
  run_folder::write_atomically(o.out, calibrated_config(c, shape, source));
  std::printf(
      "run %.3f m/cycle; one dash 100 %.2f m; kick 100 %.1f m; ball decay %.3f; kickable %.3f m\n"
      "view %.1f degrees either side, %s; ball behind perceived to %.2f m\n"
      "turn 90 at rest %.1f, turn 180 running %.1f\n"
      "goal %.2f m wide; %lld cycles\nwrote %s\n",
      c.run_speed, c.dash.back().metres, c.kick.back().metres, c.ball_decay, c.kickable_distance,
      c.view_half_angle, c.view_unlimited ? "unlimited range" : (std::to_string(c.view_range) + " m").c_str(),
      c.close_distance, c.turn_at_rest, c.turn_running, c.goal_width, c.cycles, o.out.c_str());
  return c;
}

}  // namespace run
