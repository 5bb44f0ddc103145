#include "landscape/walk.hpp"

#include <algorithm>

#include "ga/random.hpp"
#include "parallel/parallel_for.hpp"

namespace landscape {
namespace {

// Points per walk in one batch: enough for every core of every rank, few enough to keep the
// batch's chromosomes small.
constexpr int kStretch = 2000;

// One walk's steps, taken on demand.
class Walker {
 public:
  Walker(const ga::GaConfig& config, const ga::Alphabet& alphabet, std::uint64_t seed)
      : config_(config), alphabet_(alphabet), rng_(ga::mix_seed(seed, 0x77616c6b)) {}
  const ga::Chromosome& next() {
    if (steps_++ == 0) {
      here_ = ga::random_chromosome(rng_, alphabet_, config_.max_length, config_.premise_probability);
      return here_;
    }
    ga::maybe_mutate(rng_, here_, alphabet_, config_.mutation);
    const ga::Chromosome other =
        ga::random_chromosome(rng_, alphabet_, config_.max_length, config_.premise_probability);
    if (ga::chance(rng_, config_.crossover_probability))
      here_ = ga::crossover(rng_, here_, other, config_.crossover, config_.max_length).first;
    return here_;
  }

 private:
  const ga::GaConfig& config_;
  const ga::Alphabet& alphabet_;
  ga::Rng rng_;
  ga::Chromosome here_;
  long long steps_ = 0;
};

}  // namespace

std::vector<WalkRecord> random_walks(const ga::GaConfig& ga, const brain::SkillSet& skills,
                                     ga::Evaluator& evaluator, const WalkSettings& settings, int threads) {
  const ga::Alphabet alphabet(skills);
  const auto walks = static_cast<std::size_t>(settings.walks);
  std::vector<Walker> walkers;
  for (std::size_t w = 0; w < walks; ++w) walkers.emplace_back(ga, alphabet, ga::mix_seed(settings.seed, w));
  std::vector<WalkRecord> out(walks);
  for (WalkRecord& r : out) r.reserve(static_cast<std::size_t>(settings.steps));
  const std::uint64_t game_seed = ga::mix_seed(settings.seed, 0x67616d65);  // one for every point
  for (int done = 0; done < settings.steps;) {
    const auto n = static_cast<std::size_t>(std::min(kStretch, settings.steps - done));
    std::vector<ga::Chromosome> points(walks * n);
    parallel::parallel_for(walks, parallel::worker_count(threads), [&](int, std::size_t w) {
      for (std::size_t s = 0; s < n; ++s) points[w * n + s] = walkers[w].next();
    });
    std::vector<ga::Candidate> batch;
    batch.reserve(points.size());
    for (const ga::Chromosome& c : points) batch.push_back({&c, game_seed});
    std::vector<ga::Evaluation> records(batch.size());
    evaluator.evaluate(batch, records);
    for (std::size_t i = 0; i < records.size(); ++i) {
      const ga::Evaluation& e = records[i];
      out[i / n].push_back({e.fitness, static_cast<int>(e.goals + 0.5), static_cast<int>(e.kicks + 0.5)});
    }
    done += static_cast<int>(n);
  }
  return out;
}

}  // namespace landscape
