// Exact early ends (evaluation/early_end.hpp) and the decision memo (brain/decision_memo.hpp):
// every game played with them has the outcome of playing it out without, tick count included,
// for random and evolved rule sets, every default action, every skill set and simulator of
// chapters 4, 6 and 7, and so every fitness function.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "brain/skillset.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "experiment/experiment.hpp"
#include "ga/evolution.hpp"
#include "support/source_path.hpp"

namespace {

namespace fsys = std::filesystem;

// Every shipped SimpleSoccer experiment of chapters 4-7 (chapter 5: the calibrated ones), one per distinct
// player and simulator (the default action is varied anyway).
std::vector<experiment::Experiment> experiments() {
  std::vector<experiment::Experiment> out;
  std::set<std::string> seen;
  for (const char* dir : {"trainer/configs/chapter4", "trainer/configs/chapter5", "trainer/configs/chapter6",
                          "trainer/configs/chapter7"})
    for (const auto& f : fsys::recursive_directory_iterator(test_support::source_path(dir))) {
      if (f.path().extension() != ".yaml" || f.path().parent_path().filename() == "series") continue;
      experiment::Experiment e = experiment::load_experiment(f.path().string());
      if (e.environment != brain::Environment::SimpleSoccer) continue;
      e.setup.player.default_action = skills::DefaultAction::None;
      const std::string key = experiment::to_yaml(e, "m", "s") + e.membership_text + e.simulator_text;
      const std::size_t at = key.find("\nseed:"), name_end = key.find("\ntrials:");
      if (seen.insert(key.substr(name_end, at - name_end) + key.substr(key.find("\nfitness:"))).second)
        out.push_back(std::move(e));
    }
  return out;
}

// Rule sets: random ones, and the last population of a short evolution of the experiment.
std::vector<ga::Chromosome> rule_sets(const experiment::Experiment& e, std::uint64_t seed) {
  std::vector<ga::Chromosome> out;
  ga::Rng rng(seed);
  const ga::Alphabet alphabet(e.skills);
  for (int i = 0; i < 24; ++i)
    out.push_back(ga::random_chromosome(rng, alphabet, e.ga.max_length, e.ga.premise_probability));
  ga::GaConfig g = e.ga;
  g.population = 24;
  g.generations = 4;
  g.target_fitness = 0;
  ga::Evolution evo(g, e.skills, seed);
  evaluation::SimpleSoccerEvaluator evaluator(e.setup, 1);
  for (evo.evaluate(evaluator); !evo.finished(); evo.evaluate(evaluator)) evo.breed();
  for (const ga::Individual& i : evo.population()) out.push_back(i.chromosome);
  return out;
}

TEST(EarlyEnd, GamesEndedEarlyHaveTheOutcomeOfPlayingThemOut) {
  long long games = 0, ended = 0, hits = 0, misses = 0;
  std::map<std::string, long long> by_default;
  const auto all = experiments();
  ASSERT_GE(all.size(), 20u);  // the chapters' distinct players and simulators
  for (std::size_t x = 0; x < all.size(); ++x) {
    experiment::Experiment e = all[x];
    if (x % 3 == 1) e.setup.simulator.inactivity_ticks = 0;  // other limits end games elsewhere
    if (x % 3 == 2) {
      e.setup.simulator.inactivity_ticks = 37;
      e.setup.simulator.tick_limit = 613;
    }
    const auto chromosomes = rule_sets(e, 100 + x);
    simplesoccer::Game a(e.setup.simulator, 1, 0, 0), b(e.setup.simulator, 1, 0, 0);
    evaluation::EarlyEnd early(e.setup.simulator);
    brain::DecisionMemo memo;
    for (const skills::DefaultAction d : {skills::DefaultAction::None, skills::DefaultAction::Hunt1,
                                          skills::DefaultAction::Hunt2, skills::DefaultAction::Hunt3}) {
      const long long before = early.ended();
      for (std::size_t r = 0; r < chromosomes.size(); ++r) {
        const brain::RuleSet rules = ga::decode(chromosomes[r]);
        if (rules.rules.empty()) continue;
        const brain::Engine engine(rules, e.setup.player.membership, e.setup.player.engine);
        skills::Player played(engine, d, 1), cut(engine, d, 1);
        cut.use_memo(&memo);
        for (std::uint64_t k = 0; k < 2; ++k) {
          const std::uint64_t seed = x * 1000003 + r * 101 + k;
          const auto whole = evaluation::play_game(a, played, seed);
          const auto early_out = evaluation::play_game(b, cut, seed, nullptr, &early);
          ++games;
          ASSERT_EQ(whole.goals, early_out.goals) << e.name << " rule set " << r;
          ASSERT_EQ(whole.kicks, early_out.kicks) << e.name << " rule set " << r;
          ASSERT_EQ(whole.ticks, early_out.ticks) << e.name << " rule set " << r;
          ASSERT_EQ(whole.min_ball_goal_distance, early_out.min_ball_goal_distance) << e.name;
          for (const auto f : {evaluation::FitnessFunction::Goals, evaluation::FitnessFunction::RoboCup,
                               evaluation::FitnessFunction::SimpleSoccer})
            ASSERT_EQ(evaluation::fitness(f, whole, 49.0), evaluation::fitness(f, early_out, 49.0));
        }
      }
      by_default[std::string(skills::kDefaultActionWords.word(d))] += early.ended() - before;
    }
    ended = early.ended() + ended;
    hits += memo.hits();
    misses += memo.misses();
  }
  // The check must have met early ends, and under every default action.
  EXPECT_GT(ended, games / 10) << games << " games";
  for (const auto& [d, n] : by_default) EXPECT_GT(n, 0) << d;
  EXPECT_GT(hits, misses);  // and the memo answered most decisions
  std::printf("memo: %lld hits, %lld misses\n", hits, misses);
  std::printf(
      "%zu players and simulators, %lld games, %lld ended early (none %lld, hunt1 %lld, hunt2 %lld, hunt3 "
      "%lld)\n",
      all.size(), games, ended, by_default["none"], by_default["hunt1"], by_default["hunt2"],
      by_default["hunt3"]);
}

// The evaluator's records, early ends and memo on and off: the same to the last bit.
TEST(EarlyEnd, TheEvaluatorsRecordsAreUnchanged) {
  experiment::Experiment e =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter6/ha1/exp01.yaml"));
  e.setup.games = 3;
  const auto chromosomes = rule_sets(e, 7);
  std::vector<ga::Candidate> batch;
  for (std::size_t i = 0; i < chromosomes.size(); ++i) batch.push_back({&chromosomes[i], 50 + i});
  std::vector<ga::Evaluation> on(batch.size()), off(batch.size());
  evaluation::SimpleSoccerEvaluator(e.setup, 2).evaluate(batch, on);
  e.setup.early_end = e.setup.decision_memo = false;
  evaluation::SimpleSoccerEvaluator(e.setup, 2).evaluate(batch, off);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(on[i].fitness, off[i].fitness) << i;
    EXPECT_EQ(on[i].valid, off[i].valid) << i;
    EXPECT_EQ(on[i].goals, off[i].goals) << i;
    EXPECT_EQ(on[i].kicks, off[i].kicks) << i;
    EXPECT_EQ(on[i].ticks, off[i].ticks) << i;
    EXPECT_EQ(on[i].min_ball_goal_distance, off[i].min_ball_goal_distance) << i;
  }
}

}  // namespace
