#include "evaluation/fitness.hpp"

namespace evaluation {

double fitness(FitnessFunction f, const GameOutcome& g, double normaliser) {
  if (g.goals > 0) return 1.0 / (2.0 * g.goals);
  if (g.kicks == 0 || f == FitnessFunction::Goals) return 1.0;
  if (f == FitnessFunction::RoboCup) return 1.0 - g.kicks / (2.0 * g.ticks);
  return 0.5 + g.min_ball_goal_distance / (2.0 * normaliser);
}

std::optional<FitnessFunction> parse_fitness_function(std::string_view w) {
  if (w == "goals") return FitnessFunction::Goals;
  if (w == "robocup") return FitnessFunction::RoboCup;
  if (w == "simplesoccer") return FitnessFunction::SimpleSoccer;
  return std::nullopt;
}

std::string_view word(FitnessFunction f) {
  switch (f) {
    case FitnessFunction::Goals: return "goals";
    case FitnessFunction::RoboCup: return "robocup";
    default: return "simplesoccer";
  }
}

}  // namespace evaluation
