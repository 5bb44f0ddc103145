// The fitness functions of thesis 4.6.2, all minimised, in (0, 1]. With goals > 0 every one is
// 1 / (2 goals); they differ in how they reward a game without a goal.
#pragma once

#include <optional>
#include <string_view>

namespace evaluation {

enum class FitnessFunction {
  Goals,         // Equation 5: 1 without a goal
  RoboCup,       // Equation 6: 1 - kicks / (2 ticks) when the ball was kicked
  SimpleSoccer,  // Equation 7: 0.5 + dist / (2 D) when the ball was kicked
};

struct GameOutcome {
  int goals = 0;
  int kicks = 0;
  int ticks = 0;
  double min_ball_goal_distance = 0;  // the closest the ball came to the goal attacked
};

// `normaliser` is Eq 7's field length D; on the 31 x 61 field sqrt(16^2 + 62^2), so that the
// ball-movement band spans about 0.508 to 0.769 as in thesis 7.6.1.
double fitness(FitnessFunction f, const GameOutcome& g, double normaliser);

std::optional<FitnessFunction> parse_fitness_function(std::string_view word);
std::string_view word(FitnessFunction f);

}  // namespace evaluation
