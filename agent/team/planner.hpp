// What to do with the ball at a player's feet: shots, passes, dribbles and clearances.
#pragma once

#include <optional>

#include "team/actions.hpp"

namespace team {

// A kick for a player to meet the ball further on: a dribble or a pass.
struct Roll {
  double direction, speed;  // the kick's way (degrees off the body) and the ball's speed
  int cycles;               // until the ball is met
  Spot at;                  // where (ours)
  Spot velocity{};          // the ball's as it leaves (ours)
  int receiver = 0;         // a pass's, by uniform number
};

struct Shot {
  Spot at;
  double margin;  // metres the keeper would be short of reaching it
};
// The point of their goal line their goalkeeper is furthest from reaching in time.
Shot shot_target(const Situation& s);
// Whether to shoot: near their goal always, from further out when the keeper cannot get there.
bool shot_on(const Situation& s);
// A pass that a teammate meets before any opponent seen lately could get to the ball.
std::optional<Roll> pass_way(const Situation& s);
// A dribble that this player meets again before any opponent seen lately could get to it.
std::optional<Roll> dribble_way(const Situation& s);
void play_pass(const Situation& s, Memory& m, const Roll& pass, rcss::Commands& out);
void play_dribble(const Situation& s, Memory& m, const Roll& dribble, rcss::Commands& out);
// Shoot, pass or clear a ball at the feet.
void take_kick(const Situation& s, Memory& m, rcss::Commands& out);

}  // namespace team
