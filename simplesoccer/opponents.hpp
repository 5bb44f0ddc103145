#pragma once
// Opponents for the trainer's episodes against a goalkeeper and defenders (issue 42):
// hand-written controllers of East players, not evolved. They read the game's true state, as
// helios-base's players, whom they stand in for, keep a full world model. Their parameters are
// set from helios-base's goalkeeper and defenders measured on rcssserver
// (docs/results/opponents-simplesoccer.md).
#include "simplesoccer/game.hpp"

namespace simplesoccer {

struct OpponentParams {
  double keeper_power = 100;       // dash power of the goalkeeper
  double keeper_out = 0.2;         // it stands this share of the ball's distance out from the goal...
  double keeper_max_out = 6;       // ... and at most this many cells out
  double catch_reach = 2;          // cells: a ball this near a goalkeeper in its area may be caught,
  double catch_probability = 0.9;  // in each tick it is, with this probability
  double defender_power = 100;     // dash power of the defenders
  double clear_probability = 0.5;  // a defender that wins the ball clears it upfield (else holds it)
  friend bool operator==(const OpponentParams&, const OpponentParams&) = default;
};

// The goalkeeper's command: to its spot between the ball and the middle of the goal it keeps.
Command keeper_command(const Game& game, int keeper, const OpponentParams& params);
// Whether the ball is within the goalkeeper's reach inside its penalty area.
bool keeper_can_catch(const Game& game, int keeper, const OpponentParams& params);
// A defender's command: to the ball; once it is kickable, a clearance toward the other goal when
// `clears`, else nothing (it keeps the ball at its feet).
Command defender_command(const Game& game, int defender, bool clears, const OpponentParams& params);

}  // namespace simplesoccer
