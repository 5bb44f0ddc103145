// Speed of the simulator alone: one player driven by the scripted BallChaser, ticks per second.
#include <benchmark/benchmark.h>

#include "simplesoccer/game.hpp"
#include "simplesoccer/scripted.hpp"
#include "support/source_path.hpp"

namespace ss = simplesoccer;

namespace {

// Plays whole games of `cfg` back to back (Game::reset between them) and counts simulated ticks.
void run_games(benchmark::State& state, const ss::Config& cfg) {
  ss::Game game(cfg, 1, 0, 1);
  ss::BallChasers chasers(game);
  std::uint64_t seed = 1;
  std::int64_t ticks = 0, goals = 0, games = 0;
  for (auto _ : state) {
    if (game.over()) {
      ticks += game.tick_count();
      goals += game.stats().goals[0];
      ++games;
      game.reset(++seed);
      chasers = ss::BallChasers(game);
    }
    chasers.command(game);
    game.tick();
  }
  ticks += game.tick_count();
  state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  if (games > 0) state.counters["goals/game"] = static_cast<double>(goals) / static_cast<double>(games);
}

// Every game lasts exactly 1000 ticks: no goal target, no inactivity end.
void BM_FixedThousandTickGames(benchmark::State& state) {
  ss::Config cfg = ss::default_config();
  cfg.goal_target = 0;
  cfg.inactivity_ticks = 0;
  run_games(state, cfg);
}

// The shipped defaults (games end at 10 goals, so more kick-offs per tick).
void BM_DefaultConfigGames(benchmark::State& state) { run_games(state, ss::default_config()); }

// Native mode with chapter 6 vision.
void BM_NativeNarrowVisionGames(benchmark::State& state) {
  ss::Config cfg = ss::default_config();
  cfg.robocup_emulation = false;
  cfg.view_angle = 90.0;
  cfg.view_length = 5.0;
  cfg.goal_target = 0;
  cfg.inactivity_ticks = 0;
  run_games(state, cfg);
}

// The configuration calibrated to rcssserver (trainer calibrate): a 105 x 69 field of one-metre
// cells, a 120-degree view over the whole pitch, speeds by power, a rolling ball; whole
// 1200-tick games.
void BM_CalibratedGames(benchmark::State& state) {
  ss::Config cfg = ss::load_config(test_support::source_path("simplesoccer/config/calibrated.yaml"));
  cfg.goal_target = 0;
  cfg.inactivity_ticks = 0;
  cfg.ball_out_ends = false;
  run_games(state, cfg);
}

}  // namespace

BENCHMARK(BM_FixedThousandTickGames);
BENCHMARK(BM_CalibratedGames);
BENCHMARK(BM_DefaultConfigGames);
BENCHMARK(BM_NativeNarrowVisionGames);
BENCHMARK_MAIN();
