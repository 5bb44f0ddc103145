#include "run/correlate.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "cli/progress.hpp"
#include "distributed/farm.hpp"
#include "experiment/experiment.hpp"
#include "ga/random.hpp"
#include "landscape/statistics.hpp"
#include "profile/rule_file.hpp"
#include "rcss/interrupt.hpp"
#include "robocup/evaluator.hpp"
#include "run_folder/files.hpp"
#include "run_folder/seeding.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;

struct Entry {
  std::string name;
  ga::Chromosome chromosome;
  profile::Profile player;  // the rule file's profile, or the experiment's player
  std::uint64_t seed = 0;   // of its games: by its place in the list
  ga::Evaluation simplesoccer, robocup, baseline;
};

// Scores the entries with one player profile, in both environments, and in the baseline's
// SimpleSoccer when there is one.
void score(const experiment::Experiment& e, const experiment::Experiment* baseline, const CorrelateOptions& o,
           std::vector<Entry*> entries) {
  std::vector<ga::Candidate> batch;
  for (const Entry* en : entries) batch.push_back({&en->chromosome, en->seed});
  std::vector<ga::Evaluation> out(batch.size());
  const auto run = [&](experiment::Experiment x, brain::Environment env, ga::Evaluation Entry::*into) {
    experiment::set_environment(x, env);
    x.setup.games = o.games;
    const auto evaluator = distributed::evaluator(x, o.threads, o.isolation);
    // On a terminal in slices of a twentieth, so that the progress line moves (results depend on
    // seeds only); otherwise in one batch, which keeps every server or rank busy to the end.
    const std::size_t slice =
        cli::Progress::on_terminal() ? std::max<std::size_t>(1, batch.size() / 20) : batch.size();
    cli::Progress progress(std::string(brain::kEnvironmentWords.word(env)) + " rule sets",
                           static_cast<std::int64_t>(batch.size()));
    for (std::size_t i = 0; i < batch.size(); i += slice) {
      const std::size_t n = std::min(slice, batch.size() - i);
      evaluator->evaluate(std::span(batch).subspan(i, n), std::span(out).subspan(i, n));
      progress.advance(static_cast<std::int64_t>(n));
    }
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i]->*into = out[i];
  };
  run(e, brain::Environment::SimpleSoccer, &Entry::simplesoccer);
  run(e, brain::Environment::RoboCup, &Entry::robocup);
  if (!baseline) return;
  // The baseline plays the profile but keeps its own membership functions: they are the units
  // of its world (cells of its field).
  experiment::Experiment b = *baseline;
  profile::Profile p = entries.front()->player;
  p.membership =
      baseline->default_membership ? std::nullopt : std::optional(baseline->setup.player.membership);
  experiment::apply_profile(b, p, entries.front()->name);
  run(b, brain::Environment::SimpleSoccer, &Entry::baseline);
}

// Writes the random rule sets beside the CSV (NAME-rules/random-N.rules), so that each row of
// it can be played again.
void write_random(const std::vector<Entry>& entries, const CorrelateOptions& o) {
  const fsys::path dir = fsys::path(o.out).replace_extension("").string() + "-rules";
  for (const Entry& en : entries) {
    if (en.name.rfind("random-", 0) != 0) continue;
    fsys::create_directories(dir);
    const profile::RuleFile f{{"# " + en.name + " of trainer correlate, seed " + std::to_string(o.seed)},
                              true,
                              en.player,
                              ga::decode(en.chromosome)};
    run_folder::write_atomically(dir / (en.name + ".rules"), profile::to_text(f));
  }
}

}  // namespace

Correlation correlate(const CorrelateOptions& o) {
  distributed::isolate_servers(o.isolation);  // before any thread, SimpleSoccer's included
  using experiment::Experiment;
  const Experiment e =
      o.config.empty() ? experiment::default_experiment() : experiment::load_experiment(o.config);
  const profile::Profile player = experiment::player_profile(e);
  const profile::Profile fallback = o.config.empty() ? profile::Profile{} : player;  // as `trainer play`
  std::vector<Entry> entries;
  for (const auto& file : run_folder::seed_files(o.rulesets)) {
    const profile::RuleFile f = profile::load_rule_file(file.string(), fallback);
    if (!o.config.empty() && f.has_profile) {
      Experiment copy = e;
      for (const std::string& w : experiment::apply_profile(copy, f.profile, file.string()))
        spdlog::warn("{}", w);
    }
    entries.push_back(
        {file.string(), ga::encode(f.rules), f.profile, ga::mix_seed(o.seed, entries.size()), {}, {}, {}});
  }
  ga::Rng rng(ga::mix_seed(o.seed, 0x72616e64));  // "rand"
  const ga::Alphabet alphabet(e.skills);
  for (int i = 0; i < o.random; ++i) {
    ga::Chromosome c;
    do c = ga::random_chromosome(rng, alphabet, e.ga.max_length, e.ga.premise_probability);
    while (ga::decode(c).rules.empty());  // only valid rule sets: an invalid one scores 1 everywhere
    entries.push_back({"random-" + std::to_string(i + 1),
                       std::move(c),
                       player,
                       ga::mix_seed(o.seed, entries.size()),
                       {},
                       {},
                       {}});
  }
  if (entries.size() < 2)
    throw std::runtime_error("correlate: give at least two rule sets (--ruleset or --random)");

  // Each rule set plays as its profile says: the entries of one profile are scored together.
  rcss::catch_interrupts();
  std::map<std::string, std::vector<Entry*>> by_player;
  for (Entry& en : entries) {
    // Grouped by player alone: every rule set is scored in the experiment's SimpleSoccer, the
    // model under measurement, whatever world its file records.
    profile::Profile player_only = en.player;
    player_only.world = profile::World::Unknown;
    by_player[profile::to_yaml(player_only)].push_back(&en);
  }
  std::optional<Experiment> baseline;
  if (!o.baseline.empty()) baseline = experiment::load_experiment(o.baseline);
  for (const auto& [yaml, group] : by_player) {
    Experiment g = e;
    experiment::apply_profile(g, group.front()->player, group.front()->name);
    score(g, baseline ? &*baseline : nullptr, o, group);
  }

  std::vector<double> fs, fr, gs, gr, fb, gb;
  std::string csv = "rule_set,simplesoccer_fitness,simplesoccer_goals,robocup_fitness,robocup_goals";
  csv += baseline ? ",baseline_fitness,baseline_goals\n" : "\n";
  std::printf("%-48s %12s %8s %12s %8s%s\n", "rule set", "SimpleSoccer", "goals", "RoboCup", "goals",
              baseline ? "     baseline    goals" : "");
  for (const Entry& en : entries) {
    fs.push_back(en.simplesoccer.fitness);
    fr.push_back(en.robocup.fitness);
    gs.push_back(en.simplesoccer.goals);
    gr.push_back(en.robocup.goals);
    fb.push_back(en.baseline.fitness);
    gb.push_back(en.baseline.goals);
    std::printf("%-48.48s %12.4f %8.2f %12.4f %8.2f", en.name.c_str(), en.simplesoccer.fitness,
                en.simplesoccer.goals, en.robocup.fitness, en.robocup.goals);
    char row[200];
    std::snprintf(row, sizeof row, ",%.6f,%.4f,%.6f,%.4f", en.simplesoccer.fitness, en.simplesoccer.goals,
                  en.robocup.fitness, en.robocup.goals);
    csv += en.name + row;
    if (baseline) {
      std::printf(" %12.4f %8.2f", en.baseline.fitness, en.baseline.goals);
      std::snprintf(row, sizeof row, ",%.6f,%.4f", en.baseline.fitness, en.baseline.goals);
      csv += row;
    }
    std::printf("\n");
    csv += "\n";
  }
  Correlation c{static_cast<int>(entries.size()), landscape::spearman(fs, fr), landscape::spearman(gs, gr)};
  if (baseline) {
    c.baseline_fitness_rho = landscape::spearman(fb, fr);
    c.baseline_goals_rho = landscape::spearman(gb, gr);
  }
  Experiment soccer = e, robo = e;  // for the names of their fitness functions
  experiment::set_environment(soccer, brain::Environment::SimpleSoccer);
  experiment::set_environment(robo, brain::Environment::RoboCup);
  std::printf(
      "%d rule sets, %d games each in SimpleSoccer (%s fitness) and on rcssserver (%s fitness):\n"
      "Spearman rank correlation of fitness %.3f, of goals per game %.3f\n",
      c.rule_sets, o.games, std::string(evaluation::word(soccer.setup.fitness)).c_str(),
      std::string(evaluation::word(robo.setup.fitness)).c_str(), c.fitness_rho, c.goals_rho);
  if (baseline)
    std::printf(
        "baseline %s (%s fitness): Spearman rank correlation of fitness %.3f, of goals per game %.3f\n",
        o.baseline.c_str(), std::string(evaluation::word(baseline->setup.fitness)).c_str(),
        c.baseline_fitness_rho, c.baseline_goals_rho);
  if (!o.out.empty()) {
    run_folder::write_atomically(o.out, csv);
    write_random(entries, o);
  }
  return c;
}

}  // namespace run
