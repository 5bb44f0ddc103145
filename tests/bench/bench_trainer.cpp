// Speed of evaluation: full-length SimpleSoccer games with an evolved fuzzy player deciding
// every tick, the whole 20-trial Table 5 experiment (the default main job), and one
// 100,000-step landscape walk; and what bounds an MPI job's scaling: rank 0's breeding of a
// thesis-scale generation and the messages of one.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "brain/rule_text.hpp"
#include "distributed/wire.hpp"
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

// Early ends (evaluation/early_end.hpp) and the decision memo on and off, on one core: one
// 20,000-point walk of thesis Table 19 experiments 1, 3 and 7; 20 generations of one Table 16
// experiment; and one whole thesis-scale trial (500 generations of 500) of three Table 16
// experiments, one per kind of default action (Hunt 1, Hunt 2, none).
void early_end_walk(benchmark::State& state, const char* config, bool early_end) {
  experiment::Experiment e = experiment::load_experiment(test_support::source_path(config));
  e.setup.early_end = e.setup.decision_memo = early_end;
  for (auto _ : state) {
    evaluation::SimpleSoccerEvaluator evaluator(e.setup, 1);
    benchmark::DoNotOptimize(landscape::random_walks(e.ga, e.skills, evaluator, {1, 20000, e.seed}, 1));
  }
  state.counters["games/s"] =
      benchmark::Counter(20000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void early_end_evolution(benchmark::State& state, const char* config, bool early_end, int generations) {
  experiment::Experiment e = experiment::load_experiment(test_support::source_path(config));
  e.setup.early_end = e.setup.decision_memo = early_end;
  e.ga.generations = generations;
  long long games = 0;
  for (auto _ : state) {
    evaluation::SimpleSoccerEvaluator evaluator(e.setup, 1);
    ga::Evolution evo(e.ga, e.skills, e.seed);
    for (evo.evaluate(evaluator); !evo.finished(); evo.evaluate(evaluator)) evo.breed();
    games += static_cast<long long>(evo.history().size()) * e.ga.population;
  }
  state.counters["games/s"] = benchmark::Counter(static_cast<double>(games), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(early_end_walk, exp01_on, "trainer/configs/chapter7/exp01.yaml", true)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_walk, exp01_off, "trainer/configs/chapter7/exp01.yaml", false)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_walk, exp03_on, "trainer/configs/chapter7/exp03.yaml", true)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_walk, exp03_off, "trainer/configs/chapter7/exp03.yaml", false)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_walk, exp07_on, "trainer/configs/chapter7/exp07.yaml", true)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_walk, exp07_off, "trainer/configs/chapter7/exp07.yaml", false)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_evolution, ha1_exp14_on, "trainer/configs/chapter6/ha1/exp14.yaml", true, 20)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(early_end_evolution, ha1_exp14_off, "trainer/configs/chapter6/ha1/exp14.yaml", false, 20)
    ->Unit(benchmark::kSecond);
#define FS_THESIS_TRIAL(name, config)                                                   \
  BENCHMARK_CAPTURE(early_end_evolution, thesis_trial_##name##_on, config, true, 500)   \
      ->Unit(benchmark::kSecond)                                                        \
      ->Iterations(1);                                                                  \
  BENCHMARK_CAPTURE(early_end_evolution, thesis_trial_##name##_off, config, false, 500) \
      ->Unit(benchmark::kSecond)                                                        \
      ->Iterations(1)
FS_THESIS_TRIAL(ha1_exp07, "trainer/configs/chapter6/ha1/exp07.yaml");
FS_THESIS_TRIAL(ha2_exp05, "trainer/configs/chapter6/ha2/exp05.yaml");
FS_THESIS_TRIAL(none_exp01, "trainer/configs/chapter6/none/exp01.yaml");

// A stand-in for evaluation that costs nothing: fitness drawn from the candidate's seed.
class FreeEvaluator : public ga::Evaluator {
 public:
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override {
    for (std::size_t i = 0; i < batch.size(); ++i)
      out[i] = {0.5 + static_cast<double>(batch[i].seed % 1000) / 2000.0, true, 0, 0, 1000, 10};
  }
};

// The Table 11 GA of chapter 6 (500 rule sets): rank 0's work per generation besides waiting.
ga::Evolution table11_population() {
  const experiment::Experiment e =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter6/table11.yaml"));
  return ga::Evolution(e.ga, e.skills, 1);
}

void BM_BreedThesisGeneration(benchmark::State& state) {
  ga::Evolution evo = table11_population();
  FreeEvaluator free;
  for (auto _ : state) {
    evo.evaluate(free);
    evo.breed();
  }
}
BENCHMARK(BM_BreedThesisGeneration)->Unit(benchmark::kMillisecond);

// One generation's messages: its chunks encoded and decoded, and their records.
void BM_GenerationMessages(benchmark::State& state) {
  ga::Evolution evo = table11_population();
  FreeEvaluator free;
  evo.evaluate(free);
  evo.breed();
  std::vector<ga::Candidate> batch;
  for (std::size_t i = 0; i < evo.population().size(); ++i)
    batch.push_back({&evo.population()[i].chromosome, i});
  std::size_t bytes = 0;
  for (auto _ : state) {
    const distributed::Bytes chunk = distributed::encode_chunk(1, 0, batch);
    const distributed::Chunk back = distributed::decode_chunk(chunk);
    distributed::Records r;
    r.evaluations.resize(back.chromosomes.size());
    r.episodes.resize(back.chromosomes.size());
    const distributed::Bytes records = distributed::encode(r);
    benchmark::DoNotOptimize(distributed::decode_records(records));
    bytes = chunk.size() + records.size();
  }
  state.counters["bytes/generation"] = static_cast<double>(bytes);
}
BENCHMARK(BM_GenerationMessages)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
