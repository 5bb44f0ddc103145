// `trainer evolve`: runs an experiment's trials and writes the run folder:
//
//   config.yaml         the resolved experiment (every key), with membership.yaml and
//   membership.yaml     simplesoccer.yaml beside it, so the folder alone can resume the run
//   simplesoccer.yaml
//   trial-NN/generations.csv   one row per generation
//   trial-NN/checkpoint.txt    written atomically after every generation
//   trial-NN/best.rules        the trial's best rule set, when the trial is done
//   best.rules          the best rule set of all trials
//   trials.csv          one row per finished trial
//   average.svg, best.svg, goals.svg   plots in the style of thesis Figures 32-34
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace run {

struct EvolveOptions {
  std::string config;            // experiment YAML (not with resume)
  std::string resume;            // run folder to continue
  std::string out;               // run folder; default runs/<experiment>-<time>
  std::optional<int> trials;
  std::optional<int> generations;
  std::optional<std::uint64_t> seed;
  int threads = 0;               // 0: every core
  int stop_after = 0;            // testing aid: stop after this many generations (0: never)
};

// Returns the process exit status.
int evolve(const EvolveOptions& options);

}  // namespace run
