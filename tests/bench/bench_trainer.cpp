// Speed of evaluation: full-length SimpleSoccer games with an evolved fuzzy player deciding
// every tick, the whole 20-trial Table 5 experiment (the default main job), and one
// 100,000-step landscape walk.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "brain/rule_text.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "experiment/experiment.hpp"
#include "landscape/walk.hpp"
#include "run/evolve.hpp"
#include "support/source_path.hpp"

namespace {

// 1000-tick games: no goal target, no inactivity end, so every game runs its full length.
void BM_FullLengthGamesEvolvedPlayer(benchmark::State& state) {
  experiment::Experiment e = experiment::default_experiment();
  e.setup.simulator.goal_target = 0;
  e.setup.simulator.inactivity_ticks = 0;
  const brain::Engine engine(brain::load_rules(test_support::source_path("rulesets/table5-champion.rules")),
                             e.setup.player.membership, e.setup.player.engine);
  skills::Player player(engine, e.setup.player.default_action, 1);
  simplesoccer::Game game(e.setup.simulator, 1, 0, 1);
  std::uint64_t seed = 0, ticks = 0, goals = 0;
  for (auto _ : state) {
    const auto out = evaluation::play_game(game, player, ++seed);
    ticks += static_cast<std::uint64_t>(out.ticks);
    goals += static_cast<std::uint64_t>(out.goals);
  }
  state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["games/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["goals/game"] = static_cast<double>(goals) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FullLengthGamesEvolvedPlayer)->Unit(benchmark::kMicrosecond);

// The default main job: 20 trials x 25 generations x 200 rule sets, on every core.
void BM_Table5Experiment(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / ("bench-table5-" + std::to_string(::getpid()));
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    run::EvolveOptions o;
    o.config = test_support::source_path("trainer/configs/chapter4/table5.yaml");
    o.out = dir.string();
    run::evolve(o);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Table5Experiment)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One random walk of 100,000 points over the richest landscape of thesis Table 19 (experiment 1).
void BM_Walk100000Steps(benchmark::State& state) {
  const experiment::Experiment e =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter7/exp01.yaml"));
  for (auto _ : state) {
    evaluation::SimpleSoccerEvaluator evaluator(e.setup, 1);
    const auto walks = landscape::random_walks(e.ga, e.skills, evaluator, {1, 100000, e.seed}, 1);
    benchmark::DoNotOptimize(walks);
  }
}
BENCHMARK(BM_Walk100000Steps)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
