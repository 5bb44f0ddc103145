#include "evaluation/fitness.hpp"

#include <algorithm>

#include "ga/random.hpp"

namespace evaluation {

double fitness(FitnessFunction f, const GameOutcome& g, double normaliser) {
  if (g.goals > 0) return 1.0 / (2.0 * g.goals);
  if (g.kicks == 0 || f == FitnessFunction::Goals) return 1.0;
  if (f == FitnessFunction::RoboCup) return 1.0 - g.kicks / (2.0 * g.ticks);
  if (f == FitnessFunction::Opposition) {
    const double d0 = g.start_ball_goal_distance;
    const double progress = d0 > 0 ? std::min(1.0, g.min_ball_goal_distance / d0) : 1.0;
    return 0.5 + 0.3 * progress + (g.shots == 0 ? 0.1 : 0.0) + (g.lost ? 0.1 : 0.0);
  }
  return 0.5 + g.min_ball_goal_distance / (2.0 * normaliser);
}

std::uint64_t game_seed(std::uint64_t seed, int k) {
  return ga::mix_seed(seed, 0x67616d65, static_cast<std::uint64_t>(k));  // "game"
}

void GameMean::add(double fitness, const GameOutcome& g) {
  fitness_ += fitness;
  sum_.goals += g.goals;
  sum_.kicks += g.kicks;
  sum_.ticks += g.ticks;
  sum_.min_ball_goal_distance += g.min_ball_goal_distance;
  ++games_;
}

ga::Evaluation GameMean::mean() const {
  ga::Evaluation e;
  e.valid = true;
  const double n = games_;
  e.fitness = fitness_ / n;
  e.goals = sum_.goals / n;
  e.kicks = sum_.kicks / n;
  e.ticks = sum_.ticks / n;
  e.min_ball_goal_distance = sum_.min_ball_goal_distance / n;
  return e;
}

}  // namespace evaluation
