#include "run/correlate.hpp"

#include <cstdio>

#include "brain/rule_text.hpp"
#include "experiment/experiment.hpp"
#include "ga/random.hpp"
#include "landscape/statistics.hpp"
#include "rcss/interrupt.hpp"
#include "robocup/evaluator.hpp"
#include "run_folder/files.hpp"
#include "run_folder/seeding.hpp"

namespace run {
namespace {

struct Entry {
  std::string name;
  ga::Chromosome chromosome;
  ga::Evaluation simplesoccer, robocup;
};

}  // namespace

Correlation correlate(const CorrelateOptions& o) {
  robocup::isolate_servers(o.isolation);  // before any thread, SimpleSoccer's included
  using experiment::Experiment;
  const Experiment e =
      o.config.empty() ? experiment::default_experiment() : experiment::load_experiment(o.config);
  Experiment soccer = e, robo = e;
  experiment::set_environment(soccer, brain::Environment::SimpleSoccer);
  experiment::set_environment(robo, brain::Environment::RoboCup);
  std::vector<Entry> entries;
  for (const auto& file : run_folder::seed_files(o.rulesets))
    entries.push_back({file.string(), ga::encode(brain::load_rules(file.string(), e.skills)), {}, {}});
  ga::Rng rng(ga::mix_seed(o.seed, 0x72616e64));  // "rand"
  const ga::Alphabet alphabet(e.skills);
  for (int i = 0; i < o.random; ++i) {
    ga::Chromosome c;
    do c = ga::random_chromosome(rng, alphabet, e.ga.max_length, e.ga.premise_probability);
    while (ga::decode(c).rules.empty());  // only valid rule sets: an invalid one scores 1 everywhere
    entries.push_back({"random-" + std::to_string(i + 1), std::move(c), {}, {}});
  }
  if (entries.size() < 2)
    throw std::runtime_error("correlate: give at least two rule sets (--ruleset or --random)");

  std::vector<ga::Candidate> batch;
  for (std::size_t i = 0; i < entries.size(); ++i)
    batch.push_back({&entries[i].chromosome, ga::mix_seed(o.seed, i)});
  std::vector<ga::Evaluation> out(batch.size());
  soccer.setup.games = o.games;
  evaluation::SimpleSoccerEvaluator(soccer.setup, o.threads).evaluate(batch, out);
  for (std::size_t i = 0; i < entries.size(); ++i) entries[i].simplesoccer = out[i];
  robo.setup.games = o.games;
  rcss::catch_interrupts();
  robocup::RoboCupEvaluator(experiment::robocup_setup(robo, o.threads), rcss::stop_requested())
      .evaluate(batch, out);
  for (std::size_t i = 0; i < entries.size(); ++i) entries[i].robocup = out[i];

  std::vector<double> fs, fr, gs, gr;
  std::string csv = "rule_set,simplesoccer_fitness,simplesoccer_goals,robocup_fitness,robocup_goals\n";
  std::printf("%-48s %12s %8s %12s %8s\n", "rule set", "SimpleSoccer", "goals", "RoboCup", "goals");
  for (const Entry& en : entries) {
    fs.push_back(en.simplesoccer.fitness);
    fr.push_back(en.robocup.fitness);
    gs.push_back(en.simplesoccer.goals);
    gr.push_back(en.robocup.goals);
    std::printf("%-48.48s %12.4f %8.2f %12.4f %8.2f\n", en.name.c_str(), en.simplesoccer.fitness,
                en.simplesoccer.goals, en.robocup.fitness, en.robocup.goals);
    char row[160];
    std::snprintf(row, sizeof row, ",%.6f,%.4f,%.6f,%.4f\n", en.simplesoccer.fitness, en.simplesoccer.goals,
                  en.robocup.fitness, en.robocup.goals);
    csv += en.name + row;
  }
  Correlation c{static_cast<int>(entries.size()), landscape::spearman(fs, fr), landscape::spearman(gs, gr)};
  std::printf(
      "%d rule sets, %d games each in SimpleSoccer (%s fitness) and on rcssserver (%s fitness):\n"
      "Spearman rank correlation of fitness %.3f, of goals per game %.3f\n",
      c.rule_sets, o.games, std::string(evaluation::word(soccer.setup.fitness)).c_str(),
      std::string(evaluation::word(robo.setup.fitness)).c_str(), c.fitness_rho, c.goals_rho);
  if (!o.out.empty()) run_folder::write_atomically(o.out, csv);
  return c;
}

}  // namespace run
