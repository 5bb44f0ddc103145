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
#include <vector>

#include "brain/membership.hpp"
#include "profile/profile.hpp"
#include "rcss/isolation.hpp"
#include "robocup/pitch.hpp"

namespace run {

struct PlayOptions {
  std::string ruleset;
  // Experiment YAML for the player and simulator settings; empty: the defaults, in the SimpleSoccer
  // the rule file's profile records (where it records one).
  std::string config;
  int games = 100;
  std::uint64_t seed = 1;
  std::string replay;  // write the first game's replay here
  int threads = 0;     // robocup: rcssserver processes (SimpleSoccer games run on one thread)
  std::optional<brain::Environment> environment;  // overrides the config's
  std::string log_dir;                            // robocup: write game-NNN folders here
  std::string server_options;                     // robocup: options file instead of the experiment's
  rcss::Isolation isolation = rcss::Isolation::Preferred;  // robocup: the servers' network namespace
  // robocup: helios-base's own attacker plays instead of a rule set (the baseline of issue 42)
  bool helios_attacker = false;
};

struct PlaySummary {
  int games = 0;
  int games_with_goal = 0;
  double goals_per_game = 0;
  double kicks_per_game = 0;
  double mean_fitness = 0;
};

PlaySummary play(const PlayOptions& options, bool print);

// The provenance each game.yaml of `--log-dir` records, the same for every game of a play.
struct GameProvenance {
  std::string ruleset;                      // the rule set file, as given
  std::vector<std::string> ruleset_header;  // its header lines (profile::header_text)
  bool has_profile = false;                 // whether `player` is the rule file's or the experiment's
  profile::Profile player;
  std::string server, server_version, isolation;
  std::uint64_t play_seed = 0;
};
// game.yaml: the provenance, then the game's seed, start and outcome (YAML::Emitter's, so any
// path reads back as it was).
std::string game_yaml(const GameProvenance& p, std::uint64_t game_seed, const robocup::EpisodeResult& result,
                      double fitness);

}  // namespace run
