// `trainer evolve`: runs an experiment's trials and writes the run folder:
//
//   config.yaml         the resolved experiment (every key), with membership.yaml and
//   membership.yaml     simplesoccer.yaml beside it, so the folder alone can resume the run
//   simplesoccer.yaml
//   trial-NN/generations.csv   one row per generation
//   trial-NN/checkpoint.txt    written atomically after every generation
//   trial-NN/best.rules        the trial's best rule set, when the trial is done
//   best.rules          the best rule set of all trials
//   seeds/NN.rules, seeds.txt   the seed rule sets of the first population and where they came from
//   trial-NN/episodes.csv      RoboCup runs: every episode (seed, goals, kicks, cycles, end, start, shots,
//   closest) server.options, rcssserver.txt   RoboCup runs: the server options and the server's version
//   trials.csv          one row per finished trial
//   average.svg, best.svg, goals.svg   plots in the style of thesis Figures 32-34
#pragma once

#include <cstdint>
#include <optional>

#include <string>
#include <vector>
#include "brain/membership.hpp"
#include "rcss/isolation.hpp"

namespace run {

struct EvolveOptions {
  std::string config;                             // experiment YAML (not with resume)
  std::string resume;                             // run folder to continue
  std::string out;                                // run folder; default runs/<experiment>-<time>
  std::optional<brain::Environment> environment;  // --env: overrides the experiment's
  std::optional<int> trials;
  std::optional<int> generations;
  std::optional<std::uint64_t> seed;
  int threads = 0;                     // 0: every core
  int stop_after = 0;                  // testing aid: stop after this many generations (0: never)
  std::vector<std::string> seed_from;  // run folders or rule files whose rule sets seed the population
  int seed_count = 20;                 // distinct seeds taken from them (thesis Table 9: 20)
  int copies = 0;                      // copies of each seed (Table 9: 1, 3, 5 or 10); 0: the experiment's
  rcss::Isolation isolation = rcss::Isolation::Preferred;  // RoboCup: the servers\' network namespace
  std::string label;  // put before the progress line, e.g. a series' "experiment 3/70"
};

// Returns the process exit status.
int evolve(const EvolveOptions& options);

}  // namespace run
