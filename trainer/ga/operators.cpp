#include "ga/operators.hpp"

#include <algorithm>
#include <cmath>

namespace ga {
namespace {

Chromosome splice(const Chromosome& head_of, std::size_t head_end, const Chromosome& tail_of,
                  std::size_t tail_begin, int max_length) {
  Chromosome child(head_of.begin(), head_of.begin() + static_cast<long>(head_end));
  child.insert(child.end(), tail_of.begin() + static_cast<long>(tail_begin), tail_of.end());
  if (child.size() > static_cast<std::size_t>(max_length)) child.resize(static_cast<std::size_t>(max_length));
  return child;
}

std::size_t cut(Rng& rng, const Chromosome& c) {
  return static_cast<std::size_t>(uniform_below(rng, c.size() + 1));
}

}  // namespace

std::pair<Chromosome, Chromosome> crossover(Rng& rng, const Chromosome& a, const Chromosome& b,
                                            CrossoverMethod method, int max_length) {
  if (method == CrossoverMethod::OnePoint) {
    const std::size_t ca = cut(rng, a), cb = cut(rng, b);
    return {splice(a, ca, b, cb, max_length), splice(b, cb, a, ca, max_length)};
  }
  std::size_t a1 = cut(rng, a), a2 = cut(rng, a), b1 = cut(rng, b), b2 = cut(rng, b);
  if (a1 > a2) std::swap(a1, a2);
  if (b1 > b2) std::swap(b1, b2);
  auto exchange = [max_length](const Chromosome& outer, std::size_t o1, std::size_t o2,
                               const Chromosome& inner, std::size_t i1, std::size_t i2) {
    Chromosome child(outer.begin(), outer.begin() + static_cast<long>(o1));
    child.insert(child.end(), inner.begin() + static_cast<long>(i1), inner.begin() + static_cast<long>(i2));
    child.insert(child.end(), outer.begin() + static_cast<long>(o2), outer.end());
    if (child.size() > static_cast<std::size_t>(max_length))
      child.resize(static_cast<std::size_t>(max_length));
    return child;
  };
  return {exchange(a, a1, a2, b, b1, b2), exchange(b, b1, b2, a, a1, a2)};
}

void mutate(Rng& rng, Chromosome& c, const Alphabet& alphabet, int count) {
  if (c.empty()) return;
  for (int i = 0; i < count; ++i) {
    Gene& g = c[static_cast<std::size_t>(uniform_below(rng, c.size()))];
    if (is_consequent(g))
      g = random_consequent(rng, alphabet);
    else
      g = random_premise(rng, alphabet);
  }
}

void maybe_mutate(Rng& rng, Chromosome& c, const Alphabet& alphabet, const MutationPolicy& policy) {
  if (!chance(rng, policy.probability)) return;
  const int count = std::max(1, static_cast<int>(std::lround(policy.rate * static_cast<double>(c.size()))));
  mutate(rng, c, alphabet, count);
}

}  // namespace ga
