// `trainer series`: runs a whole series of experiments (thesis chapter 6) and summarises them
// in the thesis's tables. A series file lists rows of experiments:
//
//   name: table16
//   rows:
//     - label: HA1
//       experiments: [ha1/exp01.yaml, ha1/exp02.yaml]   # relative to the series file
//
// Each experiment runs into <out>/<row label, as a folder name>/<experiment name>/ (a normal run
// folder, so an interrupted series resumes where it stopped), then <out> gets
//   <name>.md / <name>.csv: per experiment the final population average fitness (mean over
//     trials), the best fitness and the most goals scored in one game (thesis Table 16);
//   <name>-scoring.md / <name>-scoring.csv: per experiment the valid evaluations and the number
//     of evaluations scoring 0, 1, ..., 8 and more than 8 goals, over every generation and trial
//     (thesis Table 15).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace run {

struct SeriesOptions {
  std::string config;
  std::string out;
  std::optional<int> trials, generations;
  int threads = 0;
};

int series(const SeriesOptions& options);

}  // namespace run
