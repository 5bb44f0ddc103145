// `trainer play`: a rule set plays games from random starts (thesis 4.7.6: 100 games), and
// reports goals per game and the share of games with at least one goal.
#pragma once

#include <cstdint>
#include <string>

namespace run {

struct PlayOptions {
  std::string ruleset;
  std::string config;       // experiment YAML for the player and simulator settings; empty: defaults
  int games = 100;
  std::uint64_t seed = 1;
  std::string replay;       // write the first game's replay here
  int threads = 0;
};

struct PlaySummary {
  int games = 0;
  int games_with_goal = 0;
  double goals_per_game = 0;
  double kicks_per_game = 0;
  double mean_fitness = 0;
};

PlaySummary play(const PlayOptions& options, bool print);

}  // namespace run
