// The fitness functions of thesis 4.6.2, all minimised, in (0, 1]. With goals > 0 every one is
// 1 / (2 goals); they differ in how they reward a game without a goal. An evaluation of several
// games takes their mean, every game from its own seed.
#pragma once

#include <cstdint>

#include "brain/word_table.hpp"
#include "ga/evaluation.hpp"

namespace evaluation {

enum class FitnessFunction {
  Goals,         // Equation 5: 1 without a goal
  RoboCup,       // Equation 6: 1 - kicks / (2 ticks) when the ball was kicked
  SimpleSoccer,  // Equation 7: 0.5 + dist / (2 D) when the ball was kicked
  // Against opposition (issue 42): 0.5 + 0.3 d / d0 + 0.1 without a shot on target + 0.1 when
  // the keeper caught the ball or an opponent won it, when the ball was kicked; d0 is the ball's
  // start distance from the goal's centre, d the least it had (d / d0 at most 1).
  Opposition,
};
inline constexpr brain::WordTable<FitnessFunction, 4> kFitnessWords{
    {"goals", "robocup", "simplesoccer", "opposition"}};
inline std::string_view word(FitnessFunction f) { return kFitnessWords.word(f); }

struct GameOutcome {
  int goals = 0;
  int kicks = 0;
  int ticks = 0;
  double min_ball_goal_distance = 0;  // the closest the ball came to the goal attacked
  // Against opposition only:
  double start_ball_goal_distance = 0;  // where the ball started from the goal attacked
  int shots = 0;                        // kicks that sent the ball on target
  bool lost = false;                    // the keeper caught the ball or an opponent won it
};

// `normaliser` is Eq 7's field length D; on the 31 x 61 field sqrt(16^2 + 62^2), so that the
// ball-movement band spans about 0.508 to 0.769 as in thesis 7.6.1.
double fitness(FitnessFunction f, const GameOutcome& g, double normaliser);

// The seed of game `k` of an evaluation with seed `seed`.
std::uint64_t game_seed(std::uint64_t seed, int k);

// The evaluation of a valid rule set over several games: fitness and counts are means.
class GameMean {
 public:
  void add(double fitness, const GameOutcome& g);
  ga::Evaluation mean() const;

 private:
  ga::Evaluation sum_;
  double fitness_ = 0;
  int games_ = 0;
};

}  // namespace evaluation
