// `trainer play`: a rule set plays games from random starts (thesis 4.7.6: 100 games), and
// reports goals per game and the share of games with at least one goal. In SimpleSoccer, or
// with --env robocup on rcssserver processes of our own, where each game can leave a folder:
//
//   game-NNN/game.rcg     the server's game log (rcssmonitor, rcsslogplayer)
//   game-NNN/cycles.csv   per cycle: true and estimated pose, percept, the rule that fired,
//                         the action chosen and the command sent
//   game-NNN/game.yaml    provenance: rule set file and its header (run, trial, fitness, seed),
//                         game seed, start, outcome, server version and options
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "brain/membership.hpp"
#include "rcss/isolation.hpp"

namespace run {

struct PlayOptions {
  std::string ruleset;
  std::string config;  // experiment YAML for the player and simulator settings; empty: defaults
  int games = 100;
  std::uint64_t seed = 1;
  std::string replay;  // write the first game's replay here
  int threads = 0;     // robocup: rcssserver processes (SimpleSoccer games run on one thread)
  std::optional<brain::Environment> environment;  // overrides the config's
  std::string log_dir;                            // robocup: write game-NNN folders here
  std::string server_options;                     // robocup: options file instead of the experiment's
  rcss::Isolation isolation = rcss::Isolation::Preferred;  // robocup: the servers' network namespace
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
