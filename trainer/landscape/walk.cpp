#include "landscape/walk.hpp"

#include "ga/random.hpp"
#include "parallel/parallel_for.hpp"

namespace landscape {
namespace {

WalkRecord walk(const ga::GaConfig& config, const ga::Alphabet& alphabet,
                const evaluation::SimpleSoccerEvaluator& evaluator, int steps, std::uint64_t seed,
                std::uint64_t game_seed) {
  ga::Rng rng(ga::mix_seed(seed, 0x77616c6b));
  simplesoccer::Game game(evaluator.setup().simulator, 1, 0, game_seed);
  WalkRecord record;
  record.reserve(static_cast<std::size_t>(steps));
  ga::Chromosome here = ga::random_chromosome(rng, alphabet, config.max_length, config.premise_probability);
  for (int s = 0; s < steps; ++s) {
    if (s > 0) {
      ga::maybe_mutate(rng, here, alphabet, config.mutation);
      const ga::Chromosome other =
          ga::random_chromosome(rng, alphabet, config.max_length, config.premise_probability);
      if (ga::chance(rng, config.crossover_probability))
        here = ga::crossover(rng, here, other, config.crossover, config.max_length).first;
    }
    const ga::Evaluation e = evaluator.evaluate_one(here, game_seed, game);
    record.push_back({e.fitness, static_cast<int>(e.goals + 0.5), static_cast<int>(e.kicks + 0.5)});
  }
  return record;
}

}  // namespace

std::vector<WalkRecord> random_walks(const ga::GaConfig& ga, const brain::SkillSet& skills,
                                     const evaluation::SimpleSoccerSetup& setup, const WalkSettings& settings,
                                     int threads) {
  const evaluation::SimpleSoccerEvaluator evaluator(setup, threads);
  const ga::Alphabet alphabet(skills);
  std::vector<WalkRecord> out(static_cast<std::size_t>(settings.walks));
  const std::uint64_t game_seed = ga::mix_seed(settings.seed, 0x67616d65);
  parallel::parallel_for(out.size(), evaluator.threads(), [&](int, std::size_t w) {
    out[w] = walk(ga, alphabet, evaluator, settings.steps, ga::mix_seed(settings.seed, w), game_seed);
  });
  return out;
}

}  // namespace landscape
