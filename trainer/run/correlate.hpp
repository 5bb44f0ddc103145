// `trainer correlate`: is SimpleSoccer a good model of RoboCup (thesis 4.7.3)? Each rule set
// (random ones, files, the best of run folders) is scored in both environments, and the
// Spearman rank correlation of the two fitness columns (and of goals per game) is reported.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rcss/isolation.hpp"

namespace run {

struct CorrelateOptions {
  std::string config;                 // experiment YAML (player settings); empty: defaults
  std::string baseline;               // another experiment whose SimpleSoccer scores them too
  std::vector<std::string> rulesets;  // rule files or run folders (their trials' best)
  int random = 20;                    // random rule sets added, of the experiment's skill set
  int games = 10;                     // games per rule set in each environment
  std::uint64_t seed = 1;
  int threads = 0;                                         // SimpleSoccer threads and rcssserver processes
  std::string out;                                         // CSV of every rule set's scores; empty: none
  rcss::Isolation isolation = rcss::Isolation::Preferred;  // the servers' network namespace
};

struct Correlation {
  int rule_sets = 0;
  double fitness_rho = 0;  // Spearman rank correlation of mean fitness
  double goals_rho = 0;    // of mean goals per game
  // The baseline's SimpleSoccer against the same RoboCup scores (0 without a baseline).
  double baseline_fitness_rho = 0, baseline_goals_rho = 0;
};

Correlation correlate(const CorrelateOptions& options);

}  // namespace run
