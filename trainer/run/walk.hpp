// `trainer walk`: fitness-landscape random walks (thesis chapter 7) and their measures.
//
// Writes a folder: config.yaml (+ membership.yaml, simplesoccer.yaml), walk-NN.csv (fitness,
// goals and kicks at every step), summary.md and measures.csv (mean, variance, fitness
// distribution, r(1), correlation length, H and M at several eps, eps*, share of neutral steps,
// pooled and per walk; with --isotropy a comparison of the walks and a verdict), and the plots
// correlogram.svg, information.svg, cumulative.svg and ring.svg.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace run {

struct WalkOptions {
  std::string config;
  std::string out;
  std::optional<int> walks, steps;
  std::optional<std::uint64_t> seed;
  int threads = 0;
  bool isotropy = false;
};

int walk(const WalkOptions& options);

}  // namespace run
