// Parent selection for a minimised fitness in (0, 1] (thesis 4.5, 4.7.4.3).
#pragma once

#include <span>
#include <vector>

#include "brain/word_table.hpp"
#include "ga/random.hpp"

namespace ga {

enum class SelectionMethod { Roulette, Tournament, Elitist };
inline constexpr brain::WordTable<SelectionMethod, 3> kSelectionWords{{"roulette", "tournament", "elitist"}};

struct SelectionPolicy {
  SelectionMethod method = SelectionMethod::Roulette;
  int tournament_size = 2;
  double tournament_selector = 0.75;  // chance that the fittest of the tournament wins
  double elite_retention = 0.05;      // share of the population copied unchanged (elitist)
};

// Chooses parents by index. Roulette: each slice is proportional to 1/f, so a non-mover
// (f = 1) keeps a chance and a 1-goal player (0.5) is twice, a 10-goal player (0.05) twenty
// times as likely to be picked. Tournament: `tournament_size` individuals drawn with
// replacement; the fittest wins with probability `tournament_selector`, otherwise a uniformly
// chosen other contestant. Elitist: the elite is carried over by elites(); the parents of
// the rest are drawn by roulette from the whole population.
class Selector {
 public:
  Selector(std::span<const double> fitness, const SelectionPolicy& policy);
  std::size_t pick(Rng& rng) const;

 private:
  std::size_t roulette(Rng& rng) const;
  std::size_t tournament(Rng& rng) const;

  std::span<const double> fitness_;
  SelectionPolicy policy_;
  std::vector<double> cumulative_;  // roulette wheel
};

// The indices of the ceil(retention * n) fittest individuals, best first; ties keep the
// lower index first so runs are reproducible. Empty unless the method is Elitist.
std::vector<std::size_t> elites(std::span<const double> fitness, const SelectionPolicy& policy);

}  // namespace ga
