#include "ga/selection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ga {

Selector::Selector(std::span<const double> fitness, const SelectionPolicy& policy)
    : fitness_(fitness), policy_(policy) {
  if (fitness.empty()) throw std::invalid_argument("selection: empty population");
  if (policy.method != SelectionMethod::Tournament) {
    double total = 0;
    for (double f : fitness) {
      total += 1.0 / std::max(f, 1e-12);
      cumulative_.push_back(total);
    }
  }
}

std::size_t Selector::pick(Rng& rng) const {
  return policy_.method == SelectionMethod::Tournament ? tournament(rng) : roulette(rng);
}

std::size_t Selector::roulette(Rng& rng) const {
  const double x = uniform01(rng) * cumulative_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), x);
  return std::min(static_cast<std::size_t>(it - cumulative_.begin()), cumulative_.size() - 1);
}

std::size_t Selector::tournament(Rng& rng) const {
  const int size = std::max(1, policy_.tournament_size);
  std::vector<std::size_t> entrants;
  for (int i = 0; i < size; ++i) entrants.push_back(uniform_below(rng, fitness_.size()));
  std::stable_sort(entrants.begin(), entrants.end(),
                   [&](std::size_t a, std::size_t b) { return fitness_[a] < fitness_[b]; });
  if (size == 1 || chance(rng, policy_.tournament_selector)) return entrants[0];
  return entrants[1 + uniform_below(rng, entrants.size() - 1)];
}

std::vector<std::size_t> elites(std::span<const double> fitness, const SelectionPolicy& policy) {
  if (policy.method != SelectionMethod::Elitist) return {};
  const auto n = static_cast<std::size_t>(
      std::ceil(policy.elite_retention * static_cast<double>(fitness.size()) - 1e-9));
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
  order.resize(std::min(n, order.size()));
  return order;
}

}  // namespace ga
