// The generational messy GA of thesis 4.4-4.6: evaluate, record, stop at the generation limit
// or when the best fitness reaches the target, else breed the next population.
#pragma once

#include <array>
#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ga/evaluation.hpp"
#include "ga/operators.hpp"
#include "ga/selection.hpp"

namespace ga {

struct GaConfig {
  int population = 200;
  int generations = 25;
  int max_length = 64;
  double premise_probability = 0.95;
  SelectionPolicy selection;
  CrossoverMethod crossover = CrossoverMethod::OnePoint;
  double crossover_probability = 0.8;
  MutationPolicy mutation;
  double target_fitness = 0.05;  // stop when the best is at or below this; 0 disables
  bool random_search = false;    // thesis 4.7.5: each generation a fresh random population
  // Against noise (not in the thesis): each generation's `leaders` fittest are evaluated
  // `leader_evaluations` times in all, and their mean stands; the run's best is one of them.
  // A noisy evaluation otherwise crowns the luckiest rule set, not the best. 0: off.
  int leaders = 0;
  int leader_evaluations = 1;
  bool judges_leaders() const { return leaders > 0 && leader_evaluations > 1; }
};

// The seed of a leader's k-th further evaluation (k >= 1), after its first with `first`.
std::uint64_t leader_seed(std::uint64_t first, int k);
// The mean of several evaluations of one rule set, field by field, summed in order.
Evaluation mean_evaluation(std::span<const Evaluation> evaluations);

struct GenerationStats {
  int generation = 0;
  double average_fitness = 0;
  double best_fitness = 1;               // of the rule sets that may be the run's best (with leaders: theirs)
  std::array<int, 10> goal_histogram{};  // valid rule sets scoring 0, 1, ..., 8, >8 goals (Table 15)
  double average_length = 0;
  double average_rules = 0;
  double average_valid_rules = 0;
  int premise_pool = 0;     // distinct premise genes in the population
  int consequent_pool = 0;  // distinct consequent genes
  int invalid = 0;          // rule sets with no valid rule
};

struct Individual {
  Chromosome chromosome;
  Evaluation evaluation;
};

class Evolution {
 public:
  // The first population holds `seeds` (truncated to the maximum length), then random
  // chromosomes (thesis 7.3) up to the population size.
  Evolution(const GaConfig& config, const brain::SkillSet& skills, std::uint64_t seed,
            const std::vector<Chromosome>& seeds = {});

  // Evaluates the current generation; candidate seeds derive from (run seed, generation, index).
  void evaluate(Evaluator& evaluator);
  bool finished() const;  // after evaluate()
  void breed();           // replaces the population by the next generation

  int generation() const { return generation_; }
  const std::vector<Individual>& population() const { return population_; }
  const std::vector<GenerationStats>& history() const { return history_; }
  const Individual& best() const { return best_; }  // best evaluated so far (first found wins ties)
  // The seed the best was evaluated with, so that it can be evaluated again; none in
  // checkpoints written before it was recorded.
  std::optional<std::uint64_t> best_seed() const { return best_seed_; }
  const GaConfig& config() const { return config_; }

  // Checkpoints hold everything the run depends on, so a resumed run continues bit for bit.
  // `provenance` (lines of text, kept as they are) says what the checkpoint belongs to; loading
  // hands it to `check` (empty for checkpoints from before provenance) before anything else is
  // read, so a mismatch is reported as such. Fields are range-checked after the checksum.
  void save(std::ostream& out, const std::string& provenance = {}) const;
  static Evolution load(std::istream& in, const GaConfig& config, const brain::SkillSet& skills,
                        const std::string& source,
                        const std::function<void(const std::string& provenance)>& check = {});

 private:
  Chromosome fresh(Rng& rng) const {
    return random_chromosome(rng, alphabet_, config_.max_length, config_.premise_probability);
  }
  GenerationStats measure(const std::vector<std::size_t>& judged) const;
  std::vector<std::size_t> evaluate_leaders(Evaluator& evaluator, std::span<const Candidate> batch,
                                            std::span<Evaluation> out) const;

  GaConfig config_;
  Alphabet alphabet_;
  std::uint64_t seed_;
  Rng rng_;
  int generation_ = 0;
  bool evaluated_ = false;
  std::vector<Individual> population_;
  std::vector<GenerationStats> history_;
  Individual best_;
  bool has_best_ = false;
  std::optional<std::uint64_t> best_seed_;
};

}  // namespace ga
