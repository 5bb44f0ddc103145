#include "experiment/experiment.hpp"

#include <algorithm>
#include <filesystem>

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"

namespace embedded {
extern const std::string_view membership_simplesoccer;
extern const std::string_view membership_robocup;
extern const std::string_view training_options;
extern const std::string_view simplesoccer_default_config;
}  // namespace embedded

namespace experiment {
namespace {

using brain::ConfigNode;
namespace fsys = std::filesystem;

// A key naming "default" (the shipped text) or a file relative to the experiment's folder:
// puts the text into `text` and returns the name to quote in its errors.
std::string default_or_file(const ConfigNode& node, const fsys::path& dir, std::string_view shipped,
                            const std::string& shipped_name, std::string& text) {
  if (node.text() == "default") {
    text = std::string(shipped);
    return shipped_name;
  }
  const fsys::path path = dir / node.text();
  try {
    text = brain::read_text_file(path);
  } catch (const std::runtime_error&) {
    node.fail("cannot open '" + path.string() + "'");
  }
  return path.string();
}

void read_ga(const ConfigNode& n, ga::GaConfig& g) {
  n.only_keys({"population", "generations", "max_length", "premise_probability", "selection",
               "tournament_size", "tournament_selector", "elite_retention", "crossover",
               "crossover_probability", "mutation_rate", "mutation_probability", "target_fitness",
               "random_search", "leaders", "leader_evaluations"});
  if (n.has("population")) g.population = static_cast<int>(n["population"].integer_in(2, 1000000));
  if (n.has("generations")) g.generations = static_cast<int>(n["generations"].integer_in(1, 1000000));
  if (n.has("max_length")) g.max_length = static_cast<int>(n["max_length"].integer_in(2, 10000));
  if (n.has("premise_probability")) g.premise_probability = n["premise_probability"].number_in(0, 1);
  if (n.has("selection")) g.selection.method = n["selection"].word(ga::kSelectionWords);
  if (n.has("tournament_size"))
    g.selection.tournament_size = static_cast<int>(n["tournament_size"].integer_in(1, 1000));
  if (n.has("tournament_selector"))
    g.selection.tournament_selector = n["tournament_selector"].number_in(0, 1);
  if (n.has("elite_retention")) g.selection.elite_retention = n["elite_retention"].number_in(0, 1);
  if (n.has("crossover")) g.crossover = n["crossover"].word(ga::kCrossoverWords);
  if (n.has("crossover_probability")) g.crossover_probability = n["crossover_probability"].number_in(0, 1);
  if (n.has("mutation_rate")) g.mutation.rate = n["mutation_rate"].number_in(0, 1);
  if (n.has("mutation_probability")) g.mutation.probability = n["mutation_probability"].number_in(0, 1);
  if (n.has("target_fitness")) g.target_fitness = n["target_fitness"].number_in(0, 1);
  if (n.has("random_search")) g.random_search = n["random_search"].boolean();
  if (n.has("leaders")) g.leaders = static_cast<int>(n["leaders"].integer_in(0, 1000000));
  if (n.has("leader_evaluations"))
    g.leader_evaluations = static_cast<int>(n["leader_evaluations"].integer_in(1, 1000));
}

void read_player(const ConfigNode& n, const fsys::path& dir, Experiment& e) {
  std::vector<std::string> keys = brain::kSkillSetKeys;
  keys.insert(keys.end(), {"default_action", "membership", "unseen", "ties", "directional"});
  n.only_keys(keys);
  evaluation::PlayerSetup& p = e.setup.player;
  if (n.has("mode") || n.has("actions")) {
    e.skills = brain::read_skillset(n);
    p.engine.mode = e.skills.mode;
  } else {
    brain::read_skillset_flags(n, e.skills);  // a flag alone changes the base's skill set
  }
  if (n.has("default_action")) p.default_action = n["default_action"].word(skills::kDefaultActionWords);
  if (n.has("unseen")) p.engine.unseen = n["unseen"].word(brain::kUnseenWords);
  if (n.has("ties")) p.engine.ties = n["ties"].word(brain::kTieWords);
  if (n.has("directional")) p.directional = n["directional"].boolean();
  if (!n.has("membership")) return;
  e.default_membership = n["membership"].text() == "default";
  if (e.default_membership) return set_environment(e, e.environment);
  const std::string source = default_or_file(n["membership"], dir, {}, {}, e.membership_text);
  p.membership = brain::parse_membership(e.membership_text, source);
}

// start: region [x min, x max, y min, y max] of the player, ball centre | at_feet | loose.
void read_start(const ConfigNode& n, evaluation::StartRegion& s) {
  n.only_keys({"region", "ball"});
  if (n.has("region")) {
    const ConfigNode r = n["region"];
    if (!r.is_sequence() || r.size() != 4)
      r.fail("expected [x min, x max, y min, y max], the rectangle the player starts in (metres)");
    s.x_min = r.at(0).number_in(-52.5, 52.5);
    s.x_max = r.at(1).number_in(-52.5, 52.5);
    s.y_min = r.at(2).number_in(-34, 34);
    s.y_max = r.at(3).number_in(-34, 34);
    if (s.x_min > s.x_max || s.y_min > s.y_max) r.fail("a minimum is above its maximum");
  }
  if (n.has("ball")) s.ball = n["ball"].word(evaluation::kStartBallWords);
}

// opposition.simplesoccer: the SimpleSoccer controllers standing in for helios-base's players. A
// key given as [low, high] is drawn afresh for each episode (evaluation::ControllerRange).
void read_controllers(const ConfigNode& n, evaluation::SimpleSoccerSetup& setup) {
  std::vector<std::string> names;
  for (const simplesoccer::ControllerKey& k : simplesoccer::controller_keys()) names.emplace_back(k.name);
  n.only_keys(names);
  std::vector<evaluation::ControllerRange>& ranges = setup.opponent_ranges;
  for (const simplesoccer::ControllerKey& k : simplesoccer::controller_keys()) {
    if (!n.has(k.name)) continue;
    std::erase_if(ranges,
                  [&k](const evaluation::ControllerRange& r) { return r.key == k.name; });  // the base's
    const ConfigNode v = n[k.name];
    const auto value = [&k](const ConfigNode& x) {
      return k.whole ? static_cast<double>(
                           x.integer_in(static_cast<long long>(k.min), static_cast<long long>(k.max)))
                     : x.number_in(k.min, k.max);
    };
    if (!v.is_sequence()) {
      simplesoccer::set_controller(setup.opponents, k.name, value(v));
      continue;
    }
    if (v.size() != 2) v.fail("expected a number or a range [low, high]");
    const double low = value(v.at(0)), high = value(v.at(1));
    if (low > high) v.fail("a range [low, high] needs low <= high");
    ranges.push_back({k.name, low, high, k.whole});
  }
  // in the keys' order, however base and experiment gave them: episodes draw them in this order
  const auto order = [](const evaluation::ControllerRange& r) {
    const auto keys = simplesoccer::controller_keys();
    return std::find_if(keys.begin(), keys.end(), [&r](const auto& k) { return r.key == k.name; }) -
           keys.begin();
  };
  std::sort(ranges.begin(), ranges.end(),
            [&order](const auto& a, const auto& b) { return order(a) < order(b); });
}

// opposition: start, half_field, defenders (none, or a goalkeeper and this many), hold_cycles,
// helios (rcssserver), simplesoccer (its controllers).
void read_opposition(const ConfigNode& n, evaluation::SimpleSoccerSetup& setup) {
  evaluation::Opposition& o = setup.opposition;
  n.only_keys({"start", "half_field", "defenders", "hold_cycles", "helios", "simplesoccer"});
  if (n.has("start")) read_start(n["start"], o.start);
  if (n.has("half_field")) o.half_field = n["half_field"].boolean();
  if (n.has("defenders")) {
    const ConfigNode d = n["defenders"];
    o.defenders =
        !d.is_map() && !d.is_sequence() && d.text() == "none" ? -1 : static_cast<int>(d.integer_in(0, 10));
  }
  if (n.has("hold_cycles")) o.hold_cycles = static_cast<int>(n["hold_cycles"].integer_in(1, 100000));
  if (n.has("helios")) {
    o.helios = n["helios"].text();
    if (o.helios == "env") o.helios.clear();
  }
  if (n.has("simplesoccer")) read_controllers(n["simplesoccer"], setup);
  if (o.half_field && o.start.x_min < 0)
    n[n.has("start") ? "start" : "half_field"].fail(
        "half_field ends an episode when the ball is back in our half, so the start region must lie in "
        "theirs "
        "(x min at least 0)");
}

void read_robocup(const ConfigNode& n, const fsys::path& dir, Experiment& e) {
  n.only_keys({"server", "servers", "options", "target_goals", "max_cycles", "idle_cycles", "ball_out_ends",
               "watchdog_ms"});
  RoboCupSettings& r = e.robocup;
  if (n.has("server")) {
    r.server = n["server"].text();
    if (r.server == "env") r.server.clear();
  }
  if (n.has("servers")) r.servers = static_cast<int>(n["servers"].integer_in(0, 256));
  if (n.has("options")) {
    const std::string source = default_or_file(n["options"], dir, embedded::training_options,
                                               "server-configs/training.options", r.options_text);
    try {
      robocup::require_referee(rcss::parse_options(r.options_text, source), source);
    } catch (const std::exception& err) {
      n["options"].fail(err.what());
    }
  }
  if (n.has("target_goals"))
    r.rules.target_goals = static_cast<int>(n["target_goals"].integer_in(1, 1000000));
  if (n.has("max_cycles")) r.rules.max_cycles = static_cast<int>(n["max_cycles"].integer_in(1, 100000000));
  if (n.has("idle_cycles")) r.rules.idle_cycles = static_cast<int>(n["idle_cycles"].integer_in(1, 100000000));
  if (n.has("ball_out_ends")) r.rules.ball_out_ends = n["ball_out_ends"].boolean();
  if (n.has("watchdog_ms")) r.watchdog_ms = static_cast<int>(n["watchdog_ms"].integer_in(100, 600000));
}

}  // namespace

void set_environment(Experiment& e, brain::Environment env) {
  e.environment = env;
  // Eq 7 measures SimpleSoccer cells; on rcssserver its counterpart is Eq 6.
  if (env == brain::Environment::RoboCup && e.setup.fitness == evaluation::FitnessFunction::SimpleSoccer)
    e.setup.fitness = evaluation::FitnessFunction::RoboCup;
  if (!e.default_membership) return;
  const bool robocup = env == brain::Environment::RoboCup;
  e.membership_text = std::string(robocup ? embedded::membership_robocup : embedded::membership_simplesoccer);
  e.setup.player.membership = brain::default_membership(env);
}

robocup::RoboCupSetup robocup_setup(const Experiment& e, int servers) {
  robocup::RoboCupSetup s;
  s.player = e.setup.player;
  s.fitness = e.setup.fitness;
  s.games = e.setup.games;
  s.servers = servers > 0 ? servers : e.robocup.servers;
  s.pitch.server.binary = rcss::server_binary(e.robocup.server);
  s.pitch.server.options = rcss::parse_options(e.robocup.options_text, "server options");
  s.pitch.rules = e.robocup.rules;
  s.pitch.opposition = e.setup.opposition;
  if (e.setup.opposition.count() > 0)
    s.pitch.opposition.helios = robocup::helios_folder(e.setup.opposition.helios);
  s.pitch.watchdog = std::chrono::milliseconds(e.robocup.watchdog_ms);
  s.pitch.player.default_action = e.setup.player.default_action;
  s.pitch.player.directional = e.setup.player.directional;
  return s;
}

profile::Profile player_profile(const Experiment& e) {
  profile::Profile p;
  const evaluation::PlayerSetup& s = e.setup.player;
  p.skills = e.skills;
  p.default_action = s.default_action;
  p.unseen = s.engine.unseen;
  p.ties = s.engine.ties;
  p.directional = s.directional;
  // Functions equal to the shipped ones of the environment are those (a resumed run reads them
  // from its folder's membership.yaml).
  if (!e.default_membership && s.membership != brain::default_membership(e.environment)) {
    p.membership = s.membership;
    p.membership_source = "inline";
  }
  // The world its rule sets are evolved in, so that a file copied alone plays there; a RoboCup
  // run evolves on rcssserver, not in its SimpleSoccer.
  p.world =
      e.environment == brain::Environment::SimpleSoccer ? profile::World::SimpleSoccer : profile::World::None;
  if (p.world == profile::World::SimpleSoccer) p.simulator = e.setup.simulator;
  return p;
}

std::vector<std::string> apply_profile(Experiment& e, const profile::Profile& p, const std::string& source) {
  const profile::Profile was = player_profile(e);
  std::vector<std::string> warnings;
  for (const std::string& key : profile::differences(was, p))
    warnings.push_back(source + ": the profile's " +
                       (key == "membership" && p.membership && was.membership
                            ? std::string("membership functions differ from the experiment's")
                            : key + " is " + profile::value_of(p, key) + ", the experiment's " +
                                  profile::value_of(was, key)) +
                       ": playing the profile's");
  evaluation::PlayerSetup& s = e.setup.player;
  e.skills = p.skills;
  s.engine.mode = p.skills.mode;
  s.engine.unseen = p.unseen;
  s.engine.ties = p.ties;
  s.default_action = p.default_action;
  s.directional = p.directional;
  e.default_membership = !p.membership;
  if (p.membership) {
    s.membership = *p.membership;
    e.membership_text = brain::membership_yaml(*p.membership, "");
  }
  set_environment(e, e.environment);  // the shipped functions of the environment, when default
  return warnings;
}

Experiment default_experiment() {
  Experiment e;
  e.robocup.options_text = std::string(embedded::training_options);
  e.setup.player.membership = brain::default_membership(brain::Environment::SimpleSoccer);
  e.membership_text = std::string(embedded::membership_simplesoccer);
  e.setup.player.engine.mode = e.skills.mode;
  e.simulator_text = std::string(embedded::simplesoccer_default_config);
  e.setup.simulator = simplesoccer::default_config();
  return e;
}

namespace {

constexpr std::size_t kMaxBaseChain = 32;

// `chain`: the files that named this one as their base, outermost first.
Experiment parse_experiment(std::string_view text, const std::string& path, std::vector<fsys::path> chain);

Experiment load_experiment(const std::string& path, std::vector<fsys::path> chain) {
  return parse_experiment(brain::read_config_text(path, "experiment file"), path, std::move(chain));
}

// The base experiment `node` names, refusing a cycle or an overlong chain and showing it.
Experiment load_base(const ConfigNode& node, const fsys::path& dir, std::vector<fsys::path> chain) {
  const fsys::path base = dir / node.text();
  // Where the file system cannot tell, the absolute path without . and .. compares instead.
  const auto canonical_of = [](const fsys::path& p) {
    std::error_code ec;
    fsys::path c = fsys::weakly_canonical(p, ec);
    return ec || c.empty() ? fsys::absolute(p).lexically_normal() : c;
  };
  const fsys::path canonical = canonical_of(base);
  const auto shown = [&] {
    std::string s;
    for (const fsys::path& p : chain) s += p.string() + " -> ";
    return s + base.string();
  };
  for (const fsys::path& p : chain)
    if (canonical_of(p) == canonical) node.fail("base experiments form a cycle: " + shown());
  if (chain.size() >= kMaxBaseChain)
    node.fail("more than " + std::to_string(kMaxBaseChain) + " base experiments in a chain: " + shown());
  return load_experiment(base.string(), std::move(chain));
}

Experiment parse_experiment(std::string_view text, const std::string& path, std::vector<fsys::path> chain) {
  chain.emplace_back(path);
  const ConfigNode root = ConfigNode::parse(text, path);
  root.only_keys({"base", "name", "environment", "trials", "seed", "ga", "fitness", "player", "simulator",
                  "snapshots", "walk", "seeding", "robocup", "opposition"});
  const fsys::path dir = fsys::path(path).parent_path();
  // An experiment may name a base experiment and change only some of its settings.
  Experiment e = root.has("base") ? load_base(root["base"], dir, chain) : default_experiment();
  e.name = root.has("name") ? root["name"].text() : fsys::path(path).stem().string();
  // The name becomes a folder under runs/: one plain path component, never a way out of it.
  if (!brain::is_plain_name(e.name))
    (root.has("name") ? root["name"] : root)
        .fail("the experiment name '" + e.name + "' " + std::string(brain::kPlainNameRule));
  if (root.has("environment")) set_environment(e, root["environment"].word(brain::kEnvironmentWords));
  if (root.has("trials")) e.trials = static_cast<int>(root["trials"].integer_in(1, 100000));
  if (root.has("seed")) e.seed = static_cast<std::uint64_t>(root["seed"].integer_in(0, (1ll << 53)));
  if (root.has("ga")) read_ga(root["ga"], e.ga);
  if (root.has("snapshots")) {
    const ConfigNode s = root["snapshots"];
    e.snapshots.clear();
    for (std::size_t i = 0; i < s.size(); ++i)
      e.snapshots.push_back(static_cast<int>(s.at(i).integer_in(1, 1000000)));
  }
  if (root.has("seeding")) {
    const ConfigNode sd = root["seeding"];
    sd.only_keys({"copies"});
    if (sd.has("copies")) e.seed_copies = static_cast<int>(sd["copies"].integer_in(1, 1000000));
  }
  if (root.has("walk")) {
    const ConfigNode w = root["walk"];
    w.only_keys({"walks", "steps"});
    if (w.has("walks")) e.walk.walks = static_cast<int>(w["walks"].integer_in(1, 100000));
    if (w.has("steps")) e.walk.steps = static_cast<int>(w["steps"].integer_in(2, 100000000));
  }
  if (root.has("fitness")) {
    const ConfigNode f = root["fitness"];
    f.only_keys({"function", "games"});
    if (f.has("function")) e.setup.fitness = f["function"].word(evaluation::kFitnessWords);
    if (f.has("games")) e.setup.games = static_cast<int>(f["games"].integer_in(1, 100000));
  }
  if (root.has("player")) read_player(root["player"], dir, e);
  if (root.has("robocup")) read_robocup(root["robocup"], dir, e);
  if (root.has("opposition")) read_opposition(root["opposition"], e.setup);
  if (e.environment == brain::Environment::RoboCup &&
      e.setup.fitness == evaluation::FitnessFunction::SimpleSoccer) {
    const ConfigNode where = root.has("fitness") ? root["fitness"] : root;
    where.fail(
        "the simplesoccer fitness function (Eq 7) needs SimpleSoccer; a robocup experiment takes robocup (Eq "
        "6), opposition or goals");
  }
  if (root.has("simulator")) {
    const std::string source = default_or_file(root["simulator"], dir, embedded::simplesoccer_default_config,
                                               "simplesoccer/config/default.yaml", e.simulator_text);
    e.setup.simulator = simplesoccer::parse_config(e.simulator_text, source);
  }
  return e;
}

}  // namespace

Experiment load_experiment(const std::string& path) { return load_experiment(path, {}); }

Experiment parse_experiment(std::string_view text, const std::string& path) {
  return parse_experiment(text, path, {});
}

std::string to_yaml(const Experiment& e, const std::string& membership_file,
                    const std::string& simulator_file, const std::string& options_file) {
  const ga::GaConfig& g = e.ga;
  const auto& p = e.setup.player;
  const auto num = [](double v) { return brain::format_number(v); };
  YAML::Emitter y;
  // A key and its value; numbers go in as their text (format_number reads back as the same double).
  const auto put = [&y](const char* key, const auto& value) {
    y << YAML::Key << key << YAML::Value << value;
  };
  y << YAML::Comment("Resolved experiment '" + e.name + "': every setting of this run.") << YAML::BeginMap;
  put("name", e.name);
  put("environment", std::string(brain::kEnvironmentWords.word(e.environment)));
  put("trials", e.trials);
  put("seed", e.seed);
  y << YAML::Key << "ga" << YAML::Value << YAML::BeginMap;
  put("population", g.population);
  put("generations", g.generations);
  put("max_length", g.max_length);
  put("premise_probability", num(g.premise_probability));
  put("selection", std::string(ga::kSelectionWords.word(g.selection.method)));
  put("tournament_size", g.selection.tournament_size);
  put("tournament_selector", num(g.selection.tournament_selector));
  put("elite_retention", num(g.selection.elite_retention));
  put("crossover", std::string(ga::kCrossoverWords.word(g.crossover)));
  put("crossover_probability", num(g.crossover_probability));
  put("mutation_rate", num(g.mutation.rate));
  put("mutation_probability", num(g.mutation.probability));
  put("target_fitness", num(g.target_fitness));
  put("random_search", g.random_search);
  put("leaders", g.leaders);
  put("leader_evaluations", g.leader_evaluations);
  y << YAML::EndMap;
  y << YAML::Key << "fitness" << YAML::Value << YAML::BeginMap;
  put("function", std::string(evaluation::word(e.setup.fitness)));
  put("games", e.setup.games);
  y << YAML::EndMap;
  y << YAML::Key << "player" << YAML::Value << YAML::BeginMap;
  brain::emit_skillset(y, e.skills);
  put("default_action", std::string(skills::kDefaultActionWords.word(p.default_action)));
  put("membership", membership_file);
  put("unseen", std::string(brain::kUnseenWords.word(p.engine.unseen)));
  put("ties", std::string(brain::kTieWords.word(p.engine.ties)));
  put("directional", p.directional);
  y << YAML::EndMap;
  put("simulator", simulator_file);
  y << YAML::Key << "snapshots" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const int s : e.snapshots) y << s;
  y << YAML::EndSeq;
  y << YAML::Key << "seeding" << YAML::Value << YAML::BeginMap;
  put("copies", e.seed_copies);
  y << YAML::EndMap;
  y << YAML::Key << "walk" << YAML::Value << YAML::BeginMap;
  put("walks", e.walk.walks);
  put("steps", e.walk.steps);
  y << YAML::EndMap;
  if (e.environment == brain::Environment::RoboCup) {
    const RoboCupSettings& r = e.robocup;
    y << YAML::Key << "robocup" << YAML::Value << YAML::BeginMap;
    put("server", r.server.empty() ? std::string("env") : r.server);
    put("servers", r.servers);
    put("options", options_file);
    put("target_goals", r.rules.target_goals);
    put("max_cycles", r.rules.max_cycles);
    put("idle_cycles", r.rules.idle_cycles);
    put("ball_out_ends", r.rules.ball_out_ends);
    put("watchdog_ms", r.watchdog_ms);
    y << YAML::EndMap;
  }
  const evaluation::Opposition& o = e.setup.opposition;
  y << YAML::Key << "opposition" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(o.start.x_min)
    << num(o.start.x_max) << num(o.start.y_min) << num(o.start.y_max) << YAML::EndSeq;
  put("ball", std::string(evaluation::kStartBallWords.word(o.start.ball)));
  y << YAML::EndMap;
  put("half_field", o.half_field);
  if (o.defenders < 0)
    put("defenders", std::string("none"));
  else
    put("defenders", o.defenders);
  put("hold_cycles", o.hold_cycles);
  put("helios", o.helios.empty() ? std::string("env") : o.helios);
  const simplesoccer::OpponentParams& c = e.setup.opponents;
  y << YAML::Key << "simplesoccer" << YAML::Value << YAML::BeginMap;
  for (const simplesoccer::ControllerKey& k : simplesoccer::controller_keys()) {
    y << YAML::Key << k.name << YAML::Value;
    const auto range = std::find_if(e.setup.opponent_ranges.begin(), e.setup.opponent_ranges.end(),
                                    [&k](const evaluation::ControllerRange& r) { return r.key == k.name; });
    if (range != e.setup.opponent_ranges.end())
      y << YAML::Flow << YAML::BeginSeq << num(range->low) << num(range->high) << YAML::EndSeq;
    else
      y << num(simplesoccer::controller(c, k.name));
  }
  y << YAML::EndMap;
  y << YAML::EndMap;
  y << YAML::EndMap;
  return brain::emitted_text(y);
}

}  // namespace experiment
