// The random walk of thesis 7.5, driven by the GA's own operators and probabilities: from a
// random rule set, each step mutates the current point with the mutation probability, draws
// another random rule set, crosses the two over with the crossover probability and steps to
// the first child (head of the current point, tail of the random one; without crossover, to
// the mutated point itself). Every point visited is played once.
//
// Common random numbers: every point of every walk of an experiment is played from the same
// random start(s) (one game seed per experiment; with `fitness.games: k`, the same k starts),
// so the landscape is one fixed function of the rule set: a fitness difference between
// neighbours comes from the rule sets, not from the noise of random starts (which would read
// as ruggedness), and walks from different starting points explore the same landscape, so
// pooling them and comparing them for isotropy is sound.
#pragma once

#include <cstdint>
#include <vector>

#include "ga/evolution.hpp"

namespace landscape {

struct Step {
  double fitness = 1;
  int goals = 0;
  int kicks = 0;
};

using WalkRecord = std::vector<Step>;

struct WalkSettings {
  int walks = 5;
  int steps = 100000;  // points visited per walk, the random start included
  std::uint64_t seed = 1;
};

// Runs the walks side by side: the next stretch of points of every walk is one batch for
// `evaluator` (threads, or the ranks of an MPI job). Walk w depends on (seed, w) only, since a
// walk's steps never depend on the fitness of its points. The walks' steps are taken on
// `threads` threads (0: every core), a walk to a thread.
std::vector<WalkRecord> random_walks(const ga::GaConfig& ga, const brain::SkillSet& skills,
                                     ga::Evaluator& evaluator, const WalkSettings& settings, int threads);

}  // namespace landscape
