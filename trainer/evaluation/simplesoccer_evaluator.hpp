// Evaluation in SimpleSoccer: the fuzzy player alone on the field (thesis 4.6.1), on every core.
// A record depends on its chromosome and seed only, never on the thread that played it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "evaluation/early_end.hpp"
#include "evaluation/fitness.hpp"
#include "evaluation/opposed_game.hpp"
#include "evaluation/opposition.hpp"
#include "evaluation/player.hpp"
#include "ga/evaluation.hpp"
#include "simplesoccer/game.hpp"
#include "simplesoccer/opponents.hpp"
#include "simplesoccer/replay.hpp"
#include "skills/player.hpp"

namespace evaluation {

struct SimpleSoccerSetup {
  simplesoccer::Config simulator;
  PlayerSetup player;
  FitnessFunction fitness = FitnessFunction::SimpleSoccer;
  int games = 1;  // fitness is the mean over this many games, each from its own random start
  // The task against a goalkeeper and defenders (issue 42), in both worlds; SimpleSoccer plays its
  // opponents with `opponents`' controllers.
  Opposition opposition;
  simplesoccer::OpponentParams opponents;
  std::vector<ControllerRange> opponent_ranges;  // keys drawn afresh for each episode
  // Games end as soon as their outcome is fixed (early_end.hpp), and decisions are memoised by
  // percept (brain/decision_memo.hpp), both with the results of doing without; off only to check
  // exactly that, and to measure what they save.
  bool early_end = true;
  bool decision_memo = true;
};

// Plays one game with `player` as West player 0 and returns what the fitness needs; when
// `replay` is given, every tick is recorded into it. With `early`, a game whose outcome is
// fixed ends there, with the same outcome.
GameOutcome play_game(simplesoccer::Game& game, skills::Player& player, std::uint64_t seed,
                      simplesoccer::Replay* replay = nullptr, EarlyEnd* early = nullptr);

class SimpleSoccerEvaluator : public ga::Evaluator {
 public:
  SimpleSoccerEvaluator(SimpleSoccerSetup setup, int threads);
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override;
  const SimpleSoccerSetup& setup() const { return setup_; }
  int threads() const { return threads_; }

 private:
  // A worker thread's own simulator and early-end bookkeeping, kept from batch to batch.
  struct Field {
    simplesoccer::Game game;
    EarlyEnd early;
    brain::DecisionMemo memo;
  };
  ga::Evaluation evaluate_one(const ga::Chromosome& chromosome, std::uint64_t seed, Field& field) const;

  SimpleSoccerSetup setup_;
  int threads_;
  std::vector<std::unique_ptr<Field>> fields_;  // by worker, made on first use
};

}  // namespace evaluation
