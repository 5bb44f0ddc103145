#include "simplesoccer/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include "simplesoccer/text_file.hpp"

namespace embedded {
extern const std::string_view simplesoccer_default_config;
}

namespace simplesoccer {
namespace {

// The words of the choice keys, in the order of their enums.
constexpr std::initializer_list<const char*> kKickOffWords{"west", "east"};
constexpr std::initializer_list<const char*> kBallStartWords{"random_centre_line", "centre_spot"};
constexpr std::initializer_list<const char*> kAfterGoalWords{"false", "true", "start"};

const char* word_of(std::initializer_list<const char*> words, std::size_t index) {
  return index < words.size() ? words.begin()[index] : "?";
}

// Carries the source name and builds "source:line:col: key: message" errors; keys are led by
// `key_prefix` where the configuration sits inside another document.
class Reader {
 public:
  explicit Reader(std::string source, std::string key_prefix = {})
      : source_(std::move(source)), prefix_(std::move(key_prefix)) {}

  [[noreturn]] void fail(const YAML::Node* node, const std::string& key, const std::string& msg) const {
    std::ostringstream out;
    out << source_;
    if (node != nullptr && node->Mark().line >= 0)
      out << ':' << node->Mark().line + 1 << ':' << node->Mark().column + 1;
    out << ": " << prefix_ << key << ": " << msg;
    throw ConfigError(out.str());
  }

  void require_map(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(&node, key, "expected a mapping of keys");
  }

  void only_keys(const YAML::Node& map, const std::string& prefix,
                 std::initializer_list<const char*> keys) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar())
        fail(&kv.first, prefix.empty() ? "(top level)" : prefix.substr(0, prefix.size() - 1),
             "a key that is not a plain word");
      const auto k = kv.first.as<std::string>();
      bool known = false;
      for (const char* allowed : keys) known = known || k == allowed;
      if (!known) fail(&kv.first, prefix + k, "unknown key");
    }
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const char* what) const {
    if (!node.IsScalar()) fail(&node, key, std::string("expected ") + what);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(&node, key, std::string("expected ") + what + ", got '" + node.Scalar() + "'");
    }
  }

  void read_int(const YAML::Node& map, const std::string& prefix, const char* k, int lo, int hi,
                int& out) const {
    const YAML::Node node = map[k];
    if (!node) return;
    const auto v = scalar<long long>(node, prefix + k, "an integer");
    if (v < lo || v > hi) fail(&node, prefix + k, range_text(lo, hi, node.Scalar()));
    out = static_cast<int>(v);
  }

  // lo_open: the lower bound itself is not allowed.
  void read_real(const YAML::Node& map, const std::string& prefix, const char* k, double lo, double hi,
                 bool lo_open, bool hi_open, double& out) const {
    const YAML::Node node = map[k];
    if (!node) return;
    const auto v = scalar<double>(node, prefix + k, "a number");
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (!ok) {
      std::ostringstream msg;
      msg << "must be in " << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']') << ", got "
          << node.Scalar();
      fail(&node, prefix + k, msg.str());
    }
    out = v;
  }

  void read_bool(const YAML::Node& map, const std::string& prefix, const char* k, bool& out) const {
    const YAML::Node node = map[k];
    if (node) out = scalar<bool>(node, prefix + k, "true or false");
  }

  // Reads a string that must be one of `names`; returns its index or -1 when the key is absent.
  int read_choice(const YAML::Node& map, const std::string& prefix, const char* k,
                  std::initializer_list<const char*> names) const {
    const YAML::Node node = map[k];
    if (!node) return -1;
    const auto v = scalar<std::string>(node, prefix + k, "a string");
    int i = 0;
    std::string list;
    for (const char* n : names) {
      if (v == n) return i;
      list += (i++ == 0 ? "" : ", ") + std::string(n);
    }
    fail(&node, prefix + k, "must be one of " + list + ", got '" + v + "'");
  }

  const std::string& source() const { return source_; }

 private:
  static std::string range_text(int lo, int hi, const std::string& got) {
    return "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + got;
  }
  std::string source_;
  std::string prefix_;
};

void read_field(const Reader& r, const YAML::Node& n, Config& c) {
  r.require_map(n, "field");
  r.only_keys(n, "field.", {"length", "width", "goal_width", "centre_circle_radius"});
  r.read_int(n, "field.", "length", 11, 1001, c.length);
  r.read_int(n, "field.", "width", 5, 1001, c.width);
  r.read_int(n, "field.", "goal_width", 1, 1001, c.goal_width);
  r.read_real(n, "field.", "centre_circle_radius", 0.0, 1000.0, false, false, c.centre_circle_radius);
}

void read_vision(const Reader& r, const YAML::Node& n, Config& c) {
  r.require_map(n, "vision");
  r.only_keys(n, "vision.", {"angle", "length", "close_distance"});
  r.read_real(n, "vision.", "angle", 0.0, 180.0, true, true, c.view_angle);
  r.read_real(n, "vision.", "length", 0.0, 10000.0, true, false, c.view_length);
  r.read_real(n, "vision.", "close_distance", 0.0, 10000.0, false, false, c.close_distance);
}

void read_actions(const Reader& r, const YAML::Node& n, Config& c) {
  r.require_map(n, "actions");
  r.only_keys(n, "actions.",
              {"kickable_distance", "dash_cells_at_full_power", "kick_cells_at_full_power",
               "robocup_emulation", "turn_limit_running", "kick_speed_at_full_power", "ball_decay",
               "dash_speed_by_power", "kick_adds_to_roll"});
  r.read_real(n, "actions.", "kickable_distance", 0.0, 100.0, false, false, c.kickable_distance);
  r.read_int(n, "actions.", "dash_cells_at_full_power", 0, 1000, c.dash_cells_at_full_power);
  r.read_int(n, "actions.", "kick_cells_at_full_power", 0, 1000, c.kick_cells_at_full_power);
  r.read_bool(n, "actions.", "robocup_emulation", c.robocup_emulation);
  r.read_real(n, "actions.", "kick_speed_at_full_power", 0.0, 100.0, true, false, c.kick_speed_at_full_power);
  r.read_real(n, "actions.", "ball_decay", 0.0, 1.0, true, false, c.ball_decay);
  r.read_bool(n, "actions.", "dash_speed_by_power", c.dash_speed_by_power);
  r.read_bool(n, "actions.", "kick_adds_to_roll", c.kick_adds_to_roll);
  r.read_real(n, "actions.", "turn_limit_running", 0.0, 180.0, false, false, c.turn_limit_running);
}

void read_game(const Reader& r, const YAML::Node& n, Config& c) {
  r.require_map(n, "game");
  r.only_keys(n, "game.",
              {"tick_limit", "inactivity_ticks", "goal_target", "kick_off", "ball_start",
               "reset_players_after_goal", "ball_out_ends"});
  r.read_int(n, "game.", "tick_limit", 1, 1000000000, c.tick_limit);
  r.read_int(n, "game.", "inactivity_ticks", 0, 1000000000, c.inactivity_ticks);
  r.read_int(n, "game.", "goal_target", 0, 1000000, c.goal_target);
  if (const int k = r.read_choice(n, "game.", "kick_off", kKickOffWords); k >= 0)
    c.kick_off = static_cast<Side>(k);
  if (const int b = r.read_choice(n, "game.", "ball_start", kBallStartWords); b >= 0)
    c.ball_start = static_cast<BallStart>(b);
  if (const int a = r.read_choice(n, "game.", "reset_players_after_goal", kAfterGoalWords); a >= 0)
    c.reset_players_after_goal = static_cast<AfterGoal>(a);
  r.read_bool(n, "game.", "ball_out_ends", c.ball_out_ends);
}

void read_root(const Reader& r, const YAML::Node& root, Config& c) {
  r.require_map(root, "(top level)");
  r.only_keys(root, "", {"field", "vision", "actions", "game"});
  if (root["field"]) read_field(r, root["field"], c);
  if (root["vision"]) read_vision(r, root["vision"], c);
  if (root["actions"]) read_actions(r, root["actions"], c);
  if (root["game"]) read_game(r, root["game"], c);
}

// The shortest text that reads back as the same double.
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

double Config::distance_normaliser() const {
  return std::hypot((width + 1) / 2.0, static_cast<double>(length + 1));
}

void validate(const Config& c, const std::string& source) {
  auto fail = [&](const char* key, const std::string& msg) {
    throw ConfigError(source + ": " + key + ": " + msg);
  };
  if (c.length % 2 == 0) fail("field.length", "must be odd so the centre line is one column");
  if (c.width % 2 == 0) fail("field.width", "must be odd so the goals are centred on one row");
  if (c.goal_width % 2 == 0 || c.goal_width > c.width)
    fail("field.goal_width", "must be odd and at most field.width (" + std::to_string(c.width) + ")");
  if (c.centre_circle_radius >= c.centre_x())
    fail("field.centre_circle_radius", "must be smaller than half the field length");
}

Config parse_config(std::string_view yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  Config c;
  if (root.IsNull()) return c;
  read_root(Reader(source), root, c);
  validate(c, source);
  return c;
}

Config read_config(const YAML::Node& node, const std::string& source, const std::string& key_prefix) {
  Config c;
  read_root(Reader(source, key_prefix), node, c);
  // The consistency checks name no key's line: they name the mapping's.
  std::string where = source;
  if (node.Mark().line >= 0)
    where += ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
  if (!key_prefix.empty()) where += ": " + key_prefix.substr(0, key_prefix.size() - 1);
  validate(c, where);
  return c;
}

std::vector<std::pair<std::string, std::string>> config_values(const Config& c) {
  const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  const auto choice = [](std::initializer_list<const char*> words, auto value) {
    return std::string(word_of(words, static_cast<std::size_t>(value)));
  };
  std::vector<std::pair<std::string, std::string>> v{
      {"field.length", std::to_string(c.length)},
      {"field.width", std::to_string(c.width)},
      {"field.goal_width", std::to_string(c.goal_width)},
      {"field.centre_circle_radius", number_text(c.centre_circle_radius)},
      {"vision.angle", number_text(c.view_angle)},
      {"vision.length", number_text(c.view_length)},
      {"vision.close_distance", number_text(c.close_distance)},
      {"actions.kickable_distance", number_text(c.kickable_distance)},
      {"actions.dash_cells_at_full_power", std::to_string(c.dash_cells_at_full_power)},
      {"actions.kick_cells_at_full_power", std::to_string(c.kick_cells_at_full_power)},
      {"actions.kick_speed_at_full_power", number_text(c.kick_speed_at_full_power)},
      {"actions.ball_decay", number_text(c.ball_decay)},
      {"actions.dash_speed_by_power", flag(c.dash_speed_by_power)},
      {"actions.robocup_emulation", flag(c.robocup_emulation)},
      {"actions.turn_limit_running", number_text(c.turn_limit_running)},
      {"game.tick_limit", std::to_string(c.tick_limit)},
      {"game.inactivity_ticks", std::to_string(c.inactivity_ticks)},
      {"game.goal_target", std::to_string(c.goal_target)},
      {"game.kick_off", choice(kKickOffWords, c.kick_off)},
      {"game.ball_start", choice(kBallStartWords, c.ball_start)},
      {"game.reset_players_after_goal", choice(kAfterGoalWords, c.reset_players_after_goal)},
      {"game.ball_out_ends", flag(c.ball_out_ends)},
  };
  // written only when set, so that rule files of worlds without it stay as they were
  if (c.kick_adds_to_roll) {
    const auto at =
        std::find_if(v.begin(), v.end(), [](const auto& kv) { return kv.first == "actions.ball_decay"; });
    v.insert(at + 1, {"actions.kick_adds_to_roll", flag(true)});
  }
  return v;
}

void emit_config(YAML::Emitter& out, const Config& c) {
  out << YAML::BeginMap;
  std::string section;
  for (const auto& [key, value] : config_values(c)) {
    const std::size_t dot = key.find('.');
    if (key.substr(0, dot) != section) {
      if (!section.empty()) out << YAML::EndMap;
      section = key.substr(0, dot);
      out << YAML::Key << section << YAML::Value << YAML::BeginMap;
    }
    // Values go in as their text: plain scalars that read back as the same numbers and words.
    out << YAML::Key << key.substr(dot + 1) << YAML::Value << value;
  }
  if (!section.empty()) out << YAML::EndMap;
  out << YAML::EndMap;
}

Config load_config(const std::string& path) {
  const TextFile f = read_text_file(path);
  if (!f.text) throw ConfigError(path + ": the configuration file: " + f.problem);
  return parse_config(*f.text, path);
}

Config default_config() {
  return parse_config(embedded::simplesoccer_default_config, "simplesoccer/config/default.yaml");
}

}  // namespace simplesoccer
