// Evaluation in SimpleSoccer: the fuzzy player alone on the field (thesis 4.6.1), on every core.
// A record depends on its chromosome and seed only, never on the thread that played it.
#pragma once

#include <cstdint>

#include "evaluation/fitness.hpp"
#include "evaluation/player.hpp"
#include "ga/evaluation.hpp"
#include "simplesoccer/game.hpp"
#include "simplesoccer/replay.hpp"
#include "skills/player.hpp"

namespace evaluation {

struct SimpleSoccerSetup {
  simplesoccer::Config simulator;
  PlayerSetup player;
  FitnessFunction fitness = FitnessFunction::SimpleSoccer;
  int games = 1;  // fitness is the mean over this many games, each from its own random start
};

// Plays one game with `player` as West player 0 and returns what the fitness needs; when
// `replay` is given, every tick is recorded into it.
GameOutcome play_game(simplesoccer::Game& game, skills::Player& player, std::uint64_t seed,
                      simplesoccer::Replay* replay = nullptr);

class SimpleSoccerEvaluator : public ga::Evaluator {
 public:
  SimpleSoccerEvaluator(SimpleSoccerSetup setup, int threads);
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override;
  // One candidate, on the calling thread.
  ga::Evaluation evaluate_one(const ga::Chromosome& chromosome, std::uint64_t seed,
                              simplesoccer::Game& game) const;
  const SimpleSoccerSetup& setup() const { return setup_; }
  int threads() const { return threads_; }

 private:
  SimpleSoccerSetup setup_;
  int threads_;
};

}  // namespace evaluation
