// The trainer command line.
#include <CLI/CLI.hpp>

#include <spdlog/spdlog.h>
#include <iostream>
#include <map>

#include "brain/membership.hpp"
#include "brain/text_io.hpp"
#include "cli/cli.hpp"
#include "distributed/farm.hpp"
#include "distributed/job.hpp"
#include "robocup/pitch.hpp"
#include "run/calibrate.hpp"
#include "run/compare.hpp"
#include "run/correlate.hpp"
#include "run/evolve.hpp"
#include "run/play.hpp"
#include "run/rules.hpp"
#include "run/series.hpp"
#include "run/view.hpp"
#include "run/walk.hpp"

namespace {

void add_series(CLI::App& app, run::SeriesOptions& o, std::int64_t& trials, std::int64_t& generations) {
  CLI::App* cmd =
      app.add_subcommand("series", "Run a series of experiments and write the thesis's summary tables");
  cmd->add_option("--config", o.config, "series YAML, e.g. trainer/configs/chapter6/series/table16.yaml")
      ->required()
      ->transform(cli::data_file());
  cmd->add_option("--trials", trials, "trials per experiment (overrides the experiments)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--generations", generations, "generations per trial (overrides the experiments)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--out", o.out, "series folder (default runs/<series>); an existing one is resumed");
  cmd->add_option("--threads", o.threads, "evaluation threads (default: every core)")
      ->check(CLI::NonNegativeNumber);
}

// An option's words for CLI11, from the one table that reads and writes them.
template <typename E, std::size_t N>
std::map<std::string, E> word_map(const brain::WordTable<E, N>& table) {
  std::map<std::string, E> m;
  for (std::size_t i = 0; i < N; ++i) m.emplace(table.words[i], static_cast<E>(i));
  return m;
}
const auto kEnvironments = word_map(brain::kEnvironmentWords);
const auto kIsolations = word_map(rcss::kIsolationWords);

// The help shows the words ("off | preferred | required"), not CLI11's {off->0,...} mapping.
template <typename E>
CLI::Validator words(const std::map<std::string, E>& m) {
  std::string said;
  for (const auto& [word, value] : m) said += (said.empty() ? "" : " | ") + word;
  return CLI::CheckedTransformer(m, CLI::ignore_case).description(said);
}

// --seed, one type everywhere: any unsigned 64-bit number.
CLI::Option* add_seed(CLI::App* cmd, std::optional<std::uint64_t>& seed, const std::string& help) {
  return cmd
      ->add_option_function<std::uint64_t>(
          "--seed", [&seed](const std::uint64_t& v) { seed = v; }, help)
      ->check(cli::seed());
}
CLI::Option* add_seed(CLI::App* cmd, std::uint64_t& seed, const std::string& help) {
  return cmd->add_option("--seed", seed, help)->check(cli::seed())->capture_default_str();
}

void add_isolation(CLI::App* cmd, rcss::Isolation& isolation) {
  cmd->add_option("--isolation", isolation,
                  "robocup: off | preferred | required: the servers in a network namespace of their own, "
                  "reachable only from here (default preferred: warn when the kernel refuses)")
      ->transform(words(kIsolations));
}

void add_evolve(CLI::App& app, run::EvolveOptions& o, std::int64_t& trials, std::int64_t& generations) {
  CLI::App* cmd =
      app.add_subcommand("evolve", "Evolve rule sets in SimpleSoccer or on rcssserver (thesis chapters 4-5)");
  add_isolation(cmd, o.isolation);
  auto* config =
      cmd->add_option("--config", o.config, "experiment YAML, e.g. trainer/configs/chapter4/table5.yaml")
          ->transform(cli::data_file());
  auto* resume =
      cmd->add_option("--resume", o.resume, "continue the run in this folder from its last checkpoint")
          ->check(CLI::ExistingDirectory);
  config->excludes(resume);
  cmd->add_option("--env", o.environment,
                  "simplesoccer | robocup (overrides the config; robocup needs RCSSSERVER)")
      ->transform(words(kEnvironments))
      ->excludes(resume);
  // A resumed run keeps the settings it was started with (its config.yaml).
  cmd->add_option("--trials", trials, "number of independent runs (overrides the config)")
      ->check(CLI::Range(1, 100000))
      ->excludes(resume);
  add_seed(cmd, o.seed, "seed of the whole run (overrides the config)")->excludes(resume);
  cmd->add_option("--generations", generations, "generations per trial (overrides the config)")
      ->check(CLI::Range(1, 1000000))
      ->excludes(resume);
  cmd->add_option("--out", o.out, "run folder (default runs/<experiment>-<date>-<time>)")->excludes(resume);
  cmd->add_option("--threads", o.threads, "evaluation threads (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--stop-after", o.stop_after, "stop after this many generations, as if killed (for tests)")
      ->group("");
  cmd->add_option("--seed-from", o.seed_from,
                  "run folders or rule files whose best rule sets seed the first population")
      ->transform(cli::data_file_or_folder())
      ->excludes(resume);
  cmd->add_option("--seed-count", o.seed_count, "distinct seeds to take (default 20)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--copies", o.copies,
                  "copies of each seed in the first population (default: the experiment's seeding.copies, 1 "
                  "unless set)")
      ->check(CLI::Range(1, 1000000));
}

void add_play(CLI::App& app, run::PlayOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("play", "Play games with a rule set (SimpleSoccer or rcssserver) and count goals");
  add_isolation(cmd, o.isolation);
  CLI::Option* ruleset =
      cmd->add_option("--ruleset", o.ruleset, "rule set file")->transform(cli::data_file());
  cmd->add_flag("--helios-attacker", o.helios_attacker,
                "robocup: helios-base's own attacker plays instead of a rule set, on the same starts "
                "(needs HELIOS or opposition.helios)")
      ->excludes(ruleset);
  cmd->add_option("--config", o.config, "experiment YAML whose player and simulator settings to use")
      ->transform(cli::data_file());
  cmd->add_option("--games", o.games, "games to play, each from a random start")
      ->check(CLI::Range(1, 100000000));
  add_seed(cmd, o.seed, "seed of the random starts");
  cmd->add_option("--replay", o.replay,
                  "write the first game's replay here (watch it with simplesoccer watch|html)");
  cmd->add_option("--env", o.environment,
                  "simplesoccer | robocup (overrides the config; robocup needs RCSSSERVER)")
      ->transform(words(kEnvironments));
  cmd->add_option("--threads", o.threads,
                  "robocup: rcssserver processes (default: every core); SimpleSoccer games run on one")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--log-dir", o.log_dir,
                  "robocup: one folder per game with the .rcg game log, cycles.csv, game.yaml");
  cmd->add_option("--server-options", o.server_options,
                  "robocup: server options file, e.g. server-configs/game.options")
      ->transform(cli::data_file());
}

void add_walk(CLI::App& app, run::WalkOptions& o, std::int64_t& walks, std::int64_t& steps) {
  CLI::App* cmd = app.add_subcommand(
      "walk", "Random walks over the fitness landscape and their measures (thesis chapter 7)");
  cmd->add_option("--config", o.config, "experiment YAML, e.g. trainer/configs/chapter7/exp01.yaml")
      ->required()
      ->transform(cli::data_file());
  cmd->add_option("--walks", walks, "number of walks (overrides the config)")->check(CLI::Range(1, 100000));
  cmd->add_option("--steps", steps, "points per walk (overrides the config)")
      ->check(CLI::Range(2, 100000000));
  add_seed(cmd, o.seed, "seed (overrides the config)");
  cmd->add_option("--out", o.out, "walk folder (default runs/<experiment>-walk-<date>-<time>)");
  cmd->add_option("--threads", o.threads, "evaluation threads (default: every core; per rank under mpirun)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--isotropy", o.isotropy, "compare the walks and give an isotropy verdict (thesis 7.6.3)");
}

void add_correlate(CLI::App& app, run::CorrelateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "correlate", "Score rule sets in SimpleSoccer and on rcssserver and rank-correlate them");
  add_isolation(cmd, o.isolation);
  cmd->add_option("--config", o.config, "experiment YAML whose player settings to use")
      ->transform(cli::data_file());
  cmd->add_option("--ruleset", o.rulesets, "rule files or run folders (their trials' best rule sets)")
      ->transform(cli::data_file_or_folder());
  cmd->add_option(
         "--baseline", o.baseline,
         "another experiment YAML whose SimpleSoccer (simulator, membership, fitness) scores them too")
      ->transform(cli::data_file());
  cmd->add_option("--random", o.random, "random valid rule sets to add (default 20)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--games", o.games, "games per rule set in each environment (default 10)")
      ->check(CLI::Range(1, 100000));
  add_seed(cmd, o.seed, "seed of the random rule sets and games");
  cmd->add_option("--threads", o.threads,
                  "SimpleSoccer threads and rcssserver processes (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", o.out, "write every rule set's scores to this CSV file");
}

void add_calibrate(CLI::App& app, run::CalibrateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Measure a live rcssserver and write the SimpleSoccer configuration that copies it");
  add_isolation(cmd, o.isolation);
  cmd->add_option("--out", o.out, "the SimpleSoccer configuration to write (YAML)")->required();
  cmd->add_option("--config", o.config,
                  "experiment YAML: its robocup section (server, options, episode rules)")
      ->transform(cli::data_file());
  cmd->add_option("--server-options", o.server_options, "server options file instead of the experiment's")
      ->transform(cli::data_file());
}

void add_compare(CLI::App& app, run::CompareOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare run folders generation by generation (e.g. seeded against random, Figures 53-54)");
  cmd->add_option("runs", o.runs, "run folders")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o.out, "folder for compare.md, compare.csv, average.svg and best.svg")->required();
}

// One write for the whole line: under mpirun, rank 0's stderr is forwarded in the pieces it was
// written in, and the abort notice that follows an error could land between them.
void report_error(const std::string& what) {
  const std::string line = "trainer: error: " + brain::printable(what, 2000) + "\n";
  std::cerr.write(line.data(), static_cast<std::streamsize>(line.size()));
  std::cerr.flush();
}

}  // namespace

int run_command(int argc, char** argv);

int main(int argc, char** argv) {
  try {
    // Under mpirun every rank starts here: rank 0 runs the command, the others serve it.
    distributed::Job job(argc, argv);
    if (job.rank() > 0) {
      spdlog::set_level(spdlog::level::off);  // progress and logs come from rank 0 only
      return distributed::serve(job);
    }
    const int status = run_command(argc, argv);
    if (status != 0 && status != 130 && job.size() > 1) job.abort(status);  // workers may wait on us
    return status;
  } catch (const std::exception& e) {
    report_error(e.what());
    return cli::kFailure;
  }
}

int run_command(int argc, char** argv) {
  CLI::App app{"Evolve, play and study fuzzy rule-based soccer players"};
  app.require_subcommand(1);
  app.fallthrough();  // --log-level after the command's name too
  cli::add_version(app, "trainer");
  std::string level = "info";
  app.add_option("--log-level", level, "what is logged to standard error")
      ->transform(cli::log_level())
      ->capture_default_str();

  run::EvolveOptions evolve;
  std::int64_t trials = 0, generations = 0;
  add_evolve(app, evolve, trials, generations);
  run::SeriesOptions series;
  std::int64_t series_trials = 0, series_generations = 0;
  add_series(app, series, series_trials, series_generations);
  run::PlayOptions play;
  add_play(app, play);
  run::CorrelateOptions correlate;
  add_correlate(app, correlate);
  run::CalibrateOptions calibrate;
  add_calibrate(app, calibrate);
  run::CompareOptions compare;
  add_compare(app, compare);
  run::WalkOptions walk;
  std::int64_t walks = 0, steps = 0;
  add_walk(app, walk, walks, steps);

  run::RulesOptions rules;
  CLI::App* rules_cmd = app.add_subcommand("rules", "Read a rule set: print it, export it, or try it");
  rules_cmd->add_option("action", rules.action, "print | fll | decide")
      ->required()
      ->check(CLI::IsMember({"print", "fll", "decide"}));
  rules_cmd->add_option("file", rules.file, "rule set file")->required()->transform(cli::data_file());
  rules_cmd->add_option("--skillset", rules.skillset, "YAML skill set the rules must fit");
  rules_cmd->add_flag("--native", rules.native, "native mode (Dash and Kick take a direction)");
  rules_cmd->add_option("--membership", rules.membership, "YAML membership functions");
  rules_cmd->add_flag("--robocup", rules.robocup, "use the RoboCup (metres) membership defaults");
  rules_cmd->add_option("--ball", rules.ball, "decide: ball DISTANCE,DIRECTION or none")->default_str("none");
  rules_cmd->add_option("--goal", rules.goal, "decide: goal DISTANCE,DIRECTION or none")->default_str("none");
  rules_cmd
      ->add_option("--opponent", rules.opponent, "decide: the nearest opponent DISTANCE,DIRECTION or none")
      ->default_str("none");

  run::ViewOptions view;
  CLI::App* view_cmd = app.add_subcommand(
      "view", "Write a page that plays back an rcssserver game log (.rcg or .rcg.gz) in a browser");
  view_cmd->add_option("game", view.game, "game log (rcg versions 4-6, plain or gzipped)")->required();
  view_cmd->add_option("--cycles", view.cycles,
                       "our player's per-cycle log (default: cycles.csv beside the game log)");
  CLI::Option* page = view_cmd->add_option("--out", view.out, "the page to write");
  view_cmd->add_flag("--summary", view.summary, "print the score, shots, catches, ball halves and set plays");
  view_cmd->add_flag("--passes", view.passes,
                     "print the passes each side said (librcsc's pass part) against what the ball did");
  view_cmd->callback([&] {
    if (page->count() == 0 && !view.summary && !view.passes)
      throw CLI::ValidationError("view", "give --out PAGE, --summary, --passes or several");
    if (const std::string why = run::out_overwrites_input(view); !why.empty())
      throw CLI::ValidationError("view", why);
  });

  run::MatchesOptions matches;
  std::string matches_side = "l";
  CLI::App* matches_cmd = app.add_subcommand(
      "matches", "The figures of a series of full matches (tools/matches), or two series with Welch's test");
  matches_cmd->add_option("series", matches.series, "one or two folders of matches (DIR/1, DIR/2, ...)")
      ->required()
      ->expected(1, 2)
      ->check(CLI::ExistingDirectory);
  matches_cmd->add_option("--side", matches_side, "whose figures: l (tools/matches's left team) or r")
      ->check(CLI::IsMember({"l", "r"}))
      ->capture_default_str();
  matches_cmd->add_option("--out", matches.out, "also write the table to this Markdown file");

  if (const auto status = cli::parse(app, "trainer", argc, argv)) return *status;
  cli::set_up_logging("trainer", level);
  try {
    if (app.got_subcommand("evolve")) {
      if (evolve.config.empty() && evolve.resume.empty())
        return cli::usage_error("trainer", "evolve: give --config FILE or --resume DIR");
      if (trials > 0) evolve.trials = static_cast<int>(trials);
      if (generations > 0) evolve.generations = static_cast<int>(generations);
      return run::evolve(evolve);
    }
    if (app.got_subcommand("series")) {
      if (series_trials > 0) series.trials = static_cast<int>(series_trials);
      if (series_generations > 0) series.generations = static_cast<int>(series_generations);
      return run::series(series);
    }
    if (app.got_subcommand("walk")) {
      if (walks > 0) walk.walks = static_cast<int>(walks);
      if (steps > 0) walk.steps = static_cast<int>(steps);
      return run::walk(walk);
    }
    if (app.got_subcommand("compare")) {
      run::compare(compare);
      return 0;
    }
    if (app.got_subcommand("calibrate")) {
      run::calibrate(calibrate);
      return 0;
    }
    if (app.got_subcommand("correlate")) {
      run::correlate(correlate);
      return 0;
    }
    if (app.got_subcommand("play")) {
      run::play(play, true);
      return 0;
    }
    if (rules_cmd->parsed()) return run::run_rules(rules);
    if (view_cmd->parsed()) return run::view_game(view);
    if (matches_cmd->parsed()) {
      matches.side = matches_side.at(0);
      return run::matches(matches);
    }
  } catch (const robocup::Interrupted&) {  // SIGINT or SIGTERM during play or correlate
    spdlog::warn("interrupted; servers stopped");
    return cli::kInterrupted;
  } catch (const std::exception& e) {
    report_error(e.what());
    return cli::kFailure;
  }
  return 0;
}
