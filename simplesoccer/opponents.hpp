#pragma once
// Opponents for the trainer's episodes against a goalkeeper and defenders (issue 42):
// hand-written controllers of East players, not evolved. They read the game's true state, as
// helios-base's players, whom they stand in for, keep a full world model. Their parameters are
// set from helios-base's goalkeeper and defenders measured on rcssserver
// (docs/results/opponents-simplesoccer.md).
#include <optional>
#include <span>
#include <string_view>

#include "simplesoccer/game.hpp"

namespace simplesoccer {

// The defaults are tools/calibrate-opponents' fit to helios-base 66fd63d on rcssserver 19, with
// probes that Shoot (docs/results/defender-model.md): a keeper that moves for a shot a tick late
// and catches within 1.5 cells, a defender that waits 7 cells goal side of the ball (its gap and
// depth read off rcssserver's logs) and goes for the ball within 3 ticks of the attacker.
struct OpponentParams {
  double keeper_power = 100;       // dash power of the goalkeeper
  int keeper_reaction = 1;         // ticks a shot travels before the goalkeeper moves for it
  double keeper_out = 0.4;         // it stands this share of the ball's distance out from the goal...
  double keeper_max_out = 6;       // ... and at most this many cells out
  double catch_reach = 1.5;        // cells: a ball this near a goalkeeper in its area may be caught,
  double catch_probability = 0.8;  // in each tick it is, with this probability
  // It goes for a ball in its penalty area that it gets to before the attacker or fewer than this
  // many ticks after, as helios-base's goalie chases (0: only for shots and balls in reach).
  int keeper_chase = 0;
  double defender_power = 100;     // dash power of the defenders
  double clear_probability = 0.5;  // a defender that wins the ball clears it upfield (else holds it)
  // helios-base's defender goes for the ball only when it gets there within `defender_reach`
  // ticks of the attacker (Bhv_BasicMove's intercept rule); else it keeps `defender_gap` cells
  // goal side of the ball, no nearer its goal than `defender_depth` cells (its formation spot).
  // A gap of 0 runs at the ball from the start.
  int defender_reach = 3;
  double defender_gap = 7;
  double defender_depth = 9;
  friend bool operator==(const OpponentParams&, const OpponentParams&) = default;
};

// The controllers' keys as an experiment's opposition.simplesoccer names them, with the values
// each may take (a whole key takes whole numbers).
struct ControllerKey {
  const char* name;
  double min, max;
  bool whole;
};
std::span<const ControllerKey> controller_keys();
// The key's value in `p`, or sets it (a whole key rounded); an unknown name throws.
double controller(const OpponentParams& p, std::string_view name);
void set_controller(OpponentParams& p, std::string_view name, double value);

// The goalkeeper's command: to its spot between the ball and the middle of the goal it keeps, or,
// when `ball_path` gives the cells a ball on its way to goal will roll through in the coming
// ticks, to the first of them it can reach in time.
Command keeper_command(const Game& game, int keeper, const OpponentParams& params,
                       std::span<const Cell> ball_path = {});
// Whether the ball, inside the goalkeeper's penalty area, is within its reach, or came within it
// on its way this tick from `ball_before`.
bool keeper_can_catch(const Game& game, int keeper, const OpponentParams& params,
                      std::optional<Cell> ball_before = std::nullopt);
// Where defender `d` stops the ball that passed within its kicking distance on its way this tick
// from `ball_before` (rcssserver's ball cannot slip through an intercepting player's reach
// between two cycles as it can between two of the grid's cells); nothing if it did not.
std::optional<Cell> defender_stops(const Game& game, int defender, Cell ball_before);
// A defender's command: to the ball when it gets there first or nearly (`defender_reach`), else
// to its spot goal side of the ball; once the ball is kickable, a clearance toward the other goal
// when `clears`, else nothing (it keeps the ball at its feet).
Command defender_command(const Game& game, int defender, bool clears, const OpponentParams& params);

}  // namespace simplesoccer
