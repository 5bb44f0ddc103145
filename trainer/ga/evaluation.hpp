// The one interface through which the GA sees evaluation: a batch of (chromosome, seed) in,
// one record per candidate out. Implementations (threads over SimpleSoccer, a pool of
// rcssserver processes, the ranks of an MPI job) must make each record depend on its
// candidate and seed only.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "ga/chromosome.hpp"

namespace ga {

struct Candidate {
  const Chromosome* chromosome = nullptr;
  std::uint64_t seed = 0;
};

struct Evaluation {
  double fitness = 1.0;  // minimised, in (0, 1]
  bool valid = false;    // the rule set has at least one valid rule
  double goals = 0;      // means over the games played (one game by default)
  double kicks = 0;
  double ticks = 0;
  double min_ball_goal_distance = 0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual void evaluate(std::span<const Candidate> batch, std::span<Evaluation> out) = 0;
  // What the last batch took, for progress lines (where it ran, how fast); empty by default.
  virtual std::string report() const { return {}; }
};

// Passes batches to another evaluator and tells `done` how many it finished (progress lines).
class CountedEvaluator : public Evaluator {
 public:
  CountedEvaluator(Evaluator& inner, std::function<void(std::size_t)> done)
      : inner_(inner), done_(std::move(done)) {}
  void evaluate(std::span<const Candidate> batch, std::span<Evaluation> out) override {
    inner_.evaluate(batch, out);
    done_(batch.size());
  }
  std::string report() const override { return inner_.report(); }

 private:
  Evaluator& inner_;
  std::function<void(std::size_t)> done_;
};

}  // namespace ga
