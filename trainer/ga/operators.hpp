// Variation operators of the messy GA (thesis 2.2.5.2-3).
#pragma once

#include <utility>

#include "brain/word_table.hpp"
#include "ga/chromosome.hpp"

namespace ga {

enum class CrossoverMethod { OnePoint, TwoPoint };
inline constexpr brain::WordTable<CrossoverMethod, 2> kCrossoverWords{{"one_point", "two_point"}};

// Cut and splice: each parent is cut at its own random point(s) and the fragments swapped, so
// the children may differ in length from their parents; each child is then truncated to
// `max_length`. One point: head(a)+tail(b), head(b)+tail(a). Two points: the middle segments
// are exchanged. Cut points lie between genes, ends included, so a fragment may be empty.
std::pair<Chromosome, Chromosome> crossover(Rng& rng, const Chromosome& a, const Chromosome& b,
                                            CrossoverMethod method, int max_length);

// Single-allele mutation: `count` randomly chosen genes are each replaced by a random gene of
// the same kind (a premise by a premise, with a random connector; a consequent by a
// consequent), so mutation never breaks the rule structure; cut and splice changes it.
void mutate(Rng& rng, Chromosome& c, const Alphabet& alphabet, int count);

// How a bred child is mutated: with probability `probability` it undergoes mutation, and then
// round(rate * length) genes (at least one) change. This reads the thesis's "mutation
// probability" (0.35) as the chance that an individual undergoes mutation, as in its random
// walk (7.5: "undergoes mutation with probability Pmutation"), and its "mutation rate" (10%)
// as the share of that individual's genes that change.
struct MutationPolicy {
  double rate = 0.10;
  double probability = 0.35;
};
void maybe_mutate(Rng& rng, Chromosome& c, const Alphabet& alphabet, const MutationPolicy& policy);

}  // namespace ga
