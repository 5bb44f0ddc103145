#pragma once
// Every SimpleSoccer parameter, loaded from YAML with each key validated.
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "simplesoccer/geometry.hpp"

namespace YAML {
class Emitter;
class Node;
}  // namespace YAML

namespace simplesoccer {

// Where the ball is placed at kick-off (game start and after every goal).
enum class BallStart : std::uint8_t { RandomCentreLine, CentreSpot };
// Where players go after a goal: they stay, are placed at random again as at the start (`true`),
// or go back to the cells they started the game in (`start`, as rcssserver's trainer re-places
// its player in our RoboCup episodes).
enum class AfterGoal : std::uint8_t { Stay, Random, StartCell };

struct Config {
  // Field: the playing area is length x width cells; goals lie just outside each end.
  int length = 61;
  int width = 31;
  int goal_width = 7;
  double centre_circle_radius = 5.0;
  // Vision diamond.
  double view_angle = 135.0;
  double view_length = 15.0;
  double close_distance = 0.0;  // objects this close are seen in any direction (0: none)
  // Actions.
  double kickable_distance = 1.5;
  int dash_cells_at_full_power = 5;
  int kick_cells_at_full_power = 25;
  double kick_speed_at_full_power = 1.0;  // cells per tick a full kick starts the ball at
  double ball_decay = 1.0;                // share of its speed a rolling ball keeps each tick
  bool dash_speed_by_power = false;       // a dash runs at power% of a cell per tick
  // A kick adds power% of kick_speed_at_full_power to the ball's roll, as rcssserver's kick adds
  // to its velocity, and the ball rolls until its speed decays away; else a kick starts the ball
  // afresh at full speed whatever the power, which sets only how far it goes.
  bool kick_adds_to_roll = false;
  bool robocup_emulation = false;
  double turn_limit_running = 180.0;  // degrees a player can turn in the tick after moving a cell
  // Game.
  int tick_limit = 1000;
  int inactivity_ticks = 100;  // 0 = never end for inactivity
  int goal_target = 10;        // 0 = no target
  Side kick_off = Side::West;
  BallStart ball_start = BallStart::RandomCentreLine;
  AfterGoal reset_players_after_goal = AfterGoal::Stay;
  bool ball_out_ends = false;  // the ball leaving the field ends the game (rcssserver's Table 8)

  int centre_x() const { return (length - 1) / 2; }
  int centre_y() const { return (width - 1) / 2; }
  // Rows of the goal mouth, inclusive.
  int goal_top() const { return centre_y() - goal_width / 2; }
  int goal_bottom() const { return centre_y() + goal_width / 2; }
  // The cell a goal is "at" for vision and ball-to-goal distances: the mouth centre, one cell
  // outside the playing area.
  Cell goal_cell(Side end) const { return {end == Side::West ? -1 : length, centre_y()}; }
  // Normaliser of thesis Eq 7: sqrt(16^2 + 62^2) for 31 x 61 (THESIS-RESULTS A1).
  double distance_normaliser() const;

  friend bool operator==(const Config&, const Config&) = default;
};

// A bad configuration value; what() names the source, the dotted key and, if known, the line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses YAML text; `source` names it in errors. Missing keys keep their defaults.
Config parse_config(std::string_view yaml_text, const std::string& source);
Config load_config(const std::string& path);
// The same from a mapping inside another document (a rule file's profile): errors name `source`
// with the node's line and column, and each key with `key_prefix` ("simulator.vision.angle").
Config read_config(const YAML::Node& node, const std::string& source, const std::string& key_prefix);
// The shipped simplesoccer/config/default.yaml (compiled in).
Config default_config();
// Throws ConfigError if fields are inconsistent (used by parse_config and Game).
void validate(const Config& c, const std::string& source);

// Every key with its value as YAML text, in the order of default.yaml ({"vision.angle", "90"}):
// what emit_config writes, and what says where two configurations differ.
std::vector<std::pair<std::string, std::string>> config_values(const Config& c);
// The configuration as a YAML mapping of its sections with every key explicit, so that it reads
// back (read_config, parse_config) as the same Config whatever the defaults become.
void emit_config(YAML::Emitter& out, const Config& c);

}  // namespace simplesoccer
