#include "run/play.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "brain/config_reader.hpp"
#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"
#include "cli/progress.hpp"
#include "evaluation/opposed_game.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "experiment/experiment.hpp"
#include "parallel/parallel_for.hpp"
#include "profile/rule_file.hpp"
#include "rcss/interrupt.hpp"
#include "robocup/evaluator.hpp"
#include "run/view.hpp"
#include "run_folder/files.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;
using experiment::Experiment;
using run_folder::write_atomically;

// One row of cycles.csv.
std::string cycle_row(const robocup::CycleRecord& r) {
  const rcss::WorldModel& w = r.session->world();
  const skills::Senses s = w.senses();
  const skills::Act& act = r.session->player().last();
  const bool rule = act.source == skills::Act::Source::Rule;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%d,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%.2f,%.1f,%d,%.2f,%.1f,%.*s,%d,%s,%.3f,", r.cycle,
                r.episode_cycle, r.goals, r.x, r.y, r.ball_x, r.ball_y, w.pose().x, w.pose().y,
                s.percept.ball_visible, s.percept.ball_distance, s.percept.ball_direction,
                s.percept.goal_visible, s.percept.goal_distance, s.percept.goal_direction,
                static_cast<int>(skills::kSourceWords.word(act.source).size()),
                skills::kSourceWords.word(act.source).data(), rule ? act.decision.output.rule + 1 : 0,
                rule ? std::string(brain::word(act.decision.output.action)).c_str() : "",
                rule ? act.decision.output.support : 0.0);
  std::string row = buf;
  for (const std::string& c : *r.commands)
    if (c != "(done)") row += (row.back() == ',' ? "" : " ") + c;
  return row + "\n";
}

const char* kCycleHeader =
    "cycle,episode_cycle,goals,x,y,ball_x,ball_y,estimated_x,estimated_y,"
    "ball_seen,ball_distance,ball_direction,goal_seen,goal_distance,goal_direction,"
    "source,rule,action,support,commands\n";

// One game's score, in either environment.
struct GameScore {
  int goals = 0, kicks = 0;
  double fitness = 1;
};

PlaySummary summarise(const std::vector<GameScore>& games, bool print) {
  PlaySummary s;
  s.games = static_cast<int>(games.size());
  double goals = 0, kicks = 0, fitness = 0;
  for (const GameScore& g : games) {
    goals += g.goals;
    kicks += g.kicks;
    fitness += g.fitness;
    s.games_with_goal += g.goals > 0;
  }
  const double n = std::max(1, s.games);
  s.goals_per_game = goals / n;
  s.kicks_per_game = kicks / n;
  s.mean_fitness = fitness / n;
  double squares = 0;
  for (const GameScore& g : games) squares += (g.goals - s.goals_per_game) * (g.goals - s.goals_per_game);
  const double se = s.games > 1 ? std::sqrt(squares / (n - 1) / n) : 0;
  if (print)
    std::printf(
        "%d games: %.3f goals per game (standard error %.3f), %.1f%% of games with at least one goal, mean "
        "fitness %.4f\n",
        s.games, s.goals_per_game, se, 100.0 * s.games_with_goal / n, s.mean_fitness);
  return s;
}

// "ended by: caught 80 (40.0%), lost 41 (20.5%), ...", and the shots on target a game.
void print_ends(const std::vector<robocup::EpisodeLog>& games, bool print) {
  if (!print || games.empty()) return;
  std::vector<int> ends(robocup::kEpisodeEndWords.words.size());
  int shots = 0;
  for (const robocup::EpisodeLog& l : games) {
    ++ends[static_cast<std::size_t>(l.result.end)];
    shots += l.result.shots;
  }
  std::string line;
  for (std::size_t k = 0; k < ends.size(); ++k)
    if (ends[k] > 0) {
      char part[80];
      std::snprintf(part, sizeof part, "%s%.*s %d (%.1f%%)", line.empty() ? "" : ", ",
                    static_cast<int>(robocup::kEpisodeEndWords.words[k].size()),
                    robocup::kEpisodeEndWords.words[k].data(), ends[k],
                    100.0 * ends[k] / static_cast<double>(games.size()));
      line += part;
    }
  std::printf("ended by: %s; shots on target %.3f a game\n", line.c_str(),
              shots / static_cast<double>(games.size()));
}

// Game `g` on its own server in `dir`, with the game log on and the per-cycle log beside it.
robocup::EpisodeLog logged_game(robocup::RoboCupSetup setup, const brain::Engine& engine, std::uint64_t seed,
                                const fsys::path& dir, const GameProvenance& provenance) {
  fsys::create_directories(dir);
  setup.servers = 1;
  setup.pitch.dir = fsys::absolute(dir);
  for (const char* o : {"server::game_logging=true", "server::game_log_dir=.", "server::game_log_fixed=true",
                        "server::game_log_fixed_name=game", "server::game_log_compression=0"})
    setup.pitch.server.options.emplace_back(o);
  std::string rows;
  robocup::EpisodeLog l;
  {  // the server writes the whole game log when it ends, with the evaluator
    robocup::RoboCupEvaluator evaluator(setup, rcss::stop_requested());
    l = evaluator.play_episode(engine, seed, 0, [&](const robocup::CycleRecord& r) {
      if (r.episode_cycle == 0) rows.clear();  // a replayed episode after a server restart
      rows += cycle_row(r);
    });
  }
  write_atomically(dir / "cycles.csv", kCycleHeader + rows);
  write_atomically(dir / "game.yaml", game_yaml(provenance, seed, l.result, l.fitness));
  try {  // the game's results are kept whatever the page does
    write_game_page(dir.string(),
                    dir.filename().string() + " of " + fsys::path(provenance.ruleset).filename().string());
  } catch (const std::exception& e) {
    spdlog::warn("no game.html: {}", brain::printable(e.what(), 400));
  }
  return l;
}

PlaySummary play_robocup(const PlayOptions& o, Experiment e, const profile::RuleFile& file, bool print) {
  experiment::set_environment(e, brain::Environment::RoboCup);
  const std::string isolation = robocup::isolate_servers(o.isolation);  // before any thread
  if (!o.server_options.empty()) {
    e.robocup.options_text = brain::read_text_file(o.server_options, "server options file");
    robocup::require_referee(rcss::parse_options(e.robocup.options_text, o.server_options), o.server_options);
  }
  const brain::Engine engine(file.rules, e.setup.player.membership, e.setup.player.engine);
  robocup::RoboCupSetup setup = experiment::robocup_setup(e, o.threads);
  if (o.helios_attacker) {
    setup.pitch.helios_attacker = true;
    setup.pitch.opposition.helios = robocup::helios_folder(e.setup.opposition.helios);
  }
  if (print)  // so a monitor can follow a real-time game: rcssmonitor --server-port P
    setup.pitch.on_start = [](const rcss::ServerProcess& s) {
      spdlog::info("rcssserver (pid {}) on port {}", static_cast<int>(s.pid()), s.port());
    };
  rcss::catch_interrupts();
  std::vector<robocup::EpisodeLog> games(static_cast<std::size_t>(o.games));
  const auto scores = [&] {
    std::vector<GameScore> out;
    for (const robocup::EpisodeLog& l : games) out.push_back({l.result.goals, l.result.kicks, l.fitness});
    return out;
  };
  if (!o.log_dir.empty()) {
    const GameProvenance p{o.helios_attacker ? std::string("helios-base's attacker") : o.ruleset,
                           profile::header_text(file),
                           file.has_profile,
                           experiment::player_profile(e),
                           setup.pitch.server.binary,
                           rcss::server_version(setup.pitch.server.binary),
                           isolation,
                           o.seed};
    cli::Progress progress("games", o.games);
    for (int g = 0; g < o.games; ++g) {
      char name[32];
      std::snprintf(name, sizeof name, "game-%03d", g + 1);
      auto& l = games[static_cast<std::size_t>(g)];
      l = logged_game(setup, engine, evaluation::game_seed(o.seed, g), fsys::path(o.log_dir) / name, p);
      progress.clear();
      if (print)
        std::printf("game %d: %d goals, %d kicks, %d cycles, ended by %s; log in %s\n", g + 1, l.result.goals,
                    l.result.kicks, l.result.cycles, std::string(robocup::word(l.result.end)).c_str(),
                    (fsys::path(o.log_dir) / name).string().c_str());
      std::fflush(stdout);
      progress.advance();
    }
    print_ends(games, print);
    return summarise(scores(), print);
  }
  robocup::RoboCupEvaluator evaluator(setup, rcss::stop_requested());
  std::mutex print_mutex;
  cli::Progress progress("games", o.games);
  parallel::parallel_for(games.size(), evaluator.servers(), [&](int k, std::size_t g) {
    auto& l = games[g];
    l = evaluator.play_episode(engine, evaluation::game_seed(o.seed, static_cast<int>(g)), k);
    {
      const std::lock_guard lock(print_mutex);
      progress.clear();
      if (print)
        std::printf("game %zu: %d goals, %d kicks, %d cycles, ended by %s\n", g + 1, l.result.goals,
                    l.result.kicks, l.result.cycles, std::string(robocup::word(l.result.end)).c_str());
      std::fflush(stdout);
    }
    progress.advance();
  });
  print_ends(games, print);
  return summarise(scores(), print);
}

// The rule file, read with its profile, which then wins over the experiment's player section
// (with a warning per key on which a given experiment differs). Without a profile it plays as
// the given experiment's player, or without one as Profile{}, as in `agent`.
profile::RuleFile read_rule_file(const PlayOptions& o, Experiment& e) {
  const profile::Profile fallback = o.config.empty() ? profile::Profile{} : experiment::player_profile(e);
  profile::RuleFile file = profile::load_rule_file(o.ruleset, fallback);
  for (const std::string& w : experiment::apply_profile(e, file.profile, o.ruleset))
    if (!o.config.empty() && file.has_profile) spdlog::warn("{}", w);
  return file;
}

// "vision.angle 90, there 135; ...": the keys on which the recorded world differs from `played`.
std::string world_differences(const simplesoccer::Config& recorded, const simplesoccer::Config& played) {
  const auto a = simplesoccer::config_values(recorded), b = simplesoccer::config_values(played);
  std::string out;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i].second != b[i].second)
      out += (out.empty() ? "" : "; ") + a[i].first + " " + a[i].second + ", there " + b[i].second;
  return out;
}

// The SimpleSoccer the rule set plays in: the one its profile records when no experiment is
// given, as the file alone should play as in its run; a given experiment's world is the one asked
// for, and a recorded world that differs from it is named.
void choose_world(const PlayOptions& o, const profile::RuleFile& file, Experiment& e) {
  const profile::Profile& p = file.profile;
  if (p.world == profile::World::SimpleSoccer) {
    if (o.config.empty()) {
      e.setup.simulator = p.simulator;
      spdlog::debug("{}: plays in the SimpleSoccer its profile records", o.ruleset);
    } else if (p.simulator != e.setup.simulator) {
      spdlog::warn(
          "{}: evolved in another SimpleSoccer than {}'s ({}): playing {}'s; without --config it plays its "
          "own",
          o.ruleset, o.config, world_differences(p.simulator, e.setup.simulator), o.config);
    }
  } else if (p.world == profile::World::Unknown && file.has_profile && o.config.empty()) {
    // A trainer's file from before profiles recorded the world (version 1): it may be from any run.
    spdlog::warn(
        "{}: its profile (version 1) does not record the SimpleSoccer it was evolved in: playing the default "
        "one; "
        "--config with its run's config.yaml plays that run's",
        o.ruleset);
  }
}

}  // namespace

std::string game_yaml(const GameProvenance& p, std::uint64_t game_seed, const robocup::EpisodeResult& result,
                      double fitness) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "ruleset" << YAML::Value << p.ruleset;
  y << YAML::Key << "ruleset_header" << YAML::Value << YAML::BeginSeq;
  for (const std::string& line : p.ruleset_header) y << line;
  y << YAML::EndSeq;
  y << YAML::Key << "player" << YAML::Value
    << YAML::Comment(p.has_profile ? "the rule file's profile" : "the rule file has none: the experiment's");
  profile::emit_profile(y, p.player);
  y << YAML::Key << "server" << YAML::Value << p.server;
  y << YAML::Key << "server_version" << YAML::Value << p.server_version;
  y << YAML::Key << "isolation" << YAML::Value << p.isolation;
  y << YAML::Key << "play_seed" << YAML::Value << p.play_seed;
  y << YAML::Key << "game_seed" << YAML::Value << game_seed;
  y << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << brain::shortest_number(result.start_x) << brain::shortest_number(result.start_y) << YAML::EndSeq;
  y << YAML::Key << "goals" << YAML::Value << result.goals;
  y << YAML::Key << "kicks" << YAML::Value << result.kicks;
  y << YAML::Key << "cycles" << YAML::Value << result.cycles;
  y << YAML::Key << "end" << YAML::Value << std::string(robocup::word(result.end));
  y << YAML::Key << "fitness" << YAML::Value << brain::shortest_number(fitness);
  y << YAML::EndMap;
  return brain::emitted_text(y);
}

PlaySummary play(const PlayOptions& o, bool print) {
  Experiment e = o.config.empty() ? experiment::default_experiment() : experiment::load_experiment(o.config);
  if (o.helios_attacker) {
    if (o.environment == brain::Environment::SimpleSoccer ||
        (!o.environment && e.environment != brain::Environment::RoboCup))
      throw std::runtime_error(
          "--helios-attacker plays on rcssserver: give a robocup experiment or --env robocup");
    return play_robocup(o, std::move(e), profile::RuleFile{}, print);
  }
  if (o.ruleset.empty())
    throw std::runtime_error("play needs --ruleset FILE (or, on rcssserver, --helios-attacker)");
  const profile::RuleFile file = read_rule_file(o, e);  // in the experiment's own environment
  if (o.environment) experiment::set_environment(e, *o.environment);
  if (e.environment == brain::Environment::RoboCup) return play_robocup(o, std::move(e), file, print);
  choose_world(o, file, e);
  const brain::Engine engine(file.rules, e.setup.player.membership, e.setup.player.engine);
  skills::Player player(engine, e.setup.player.default_action, o.seed);
  const evaluation::Opposition& task = e.setup.opposition;
  simplesoccer::Game game(e.setup.simulator, 1, task.count(), o.seed);
  std::vector<GameScore> scores;
  std::vector<robocup::EpisodeLog> ends;  // against opponents, as on rcssserver
  for (int g = 0; g < o.games; ++g) {
    simplesoccer::Replay replay;
    const bool record = g == 0 && !o.replay.empty();
    const std::uint64_t seed = evaluation::game_seed(o.seed, g);
    evaluation::GameOutcome out;
    if (task.count() > 0) {
      const evaluation::OpposedOutcome opposed = evaluation::play_opposed(
          game, player, seed, task,
          evaluation::episode_controllers(e.setup.opponents, e.setup.opponent_ranges, seed),
          record ? &replay : nullptr);
      out = opposed.game;
      robocup::EpisodeLog l;
      l.result.end = opposed.end;
      l.result.shots = out.shots;
      ends.push_back(l);
    } else {
      out = evaluation::play_game(game, player, seed, record ? &replay : nullptr);
    }
    if (record) simplesoccer::save_replay(o.replay, replay);
    scores.push_back({out.goals, out.kicks,
                      evaluation::fitness(e.setup.fitness, out, e.setup.simulator.distance_normaliser())});
    if (print && task.count() > 0)
      std::printf("game %d: %d goals, %d kicks, %d ticks, ended by %s\n", g + 1, out.goals, out.kicks,
                  out.ticks, std::string(evaluation::word(ends.back().result.end)).c_str());
    else if (print)
      std::printf("game %d: %d goals, %d kicks, %d ticks\n", g + 1, out.goals, out.kicks, out.ticks);
  }
  print_ends(ends, print);
  return summarise(scores, print);
}

}  // namespace run
