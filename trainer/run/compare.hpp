// `trainer compare`: runs side by side, generation by generation (thesis Figures 53 and 54,
// seeded against random first populations): each run folder's population average and best
// fitness, as the mean, spread and range over its trials. Writes compare.md, compare.csv,
// average.svg and best.svg to the output folder.
#pragma once

#include <string>
#include <vector>

namespace run {

struct CompareOptions {
  std::vector<std::string> runs;  // run folders (trial-NN/generations.csv)
  std::string out;                // the folder written
};

struct ArmGeneration {  // one run's generation over its trials
  int trials = 0;
  double average_mean = 0, average_sd = 0, average_min = 0, average_max = 0;
  double best_mean = 0, best_sd = 0, best_min = 0, best_max = 0;
};

// By run, by generation (as far as every trial of that run got).
std::vector<std::vector<ArmGeneration>> compare(const CompareOptions& options);

}  // namespace run
