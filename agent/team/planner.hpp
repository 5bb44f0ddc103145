// The planner: what to do with the ball at a player's feet. Every ball move it can make (shots,
// passes to a teammate's feet or ahead of it, through passes into the space beyond it,
// dribbles, holding the ball, clearances) is generated as a candidate, each pass and dribble
// checked against every opponent seen lately (Situation::beaten_to) and each hold against their
// distance, and one evaluator scores them all.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "team/actions.hpp"

namespace team {

inline constexpr double kPassMin = 3, kPassMax = 35;  // metres from the ball to a teammate passed to

enum class Move : std::uint8_t { Shot, Pass, ThroughPass, Dribble, Hold, Clear };

struct BallMove {
  Move kind = Move::Pass;
  double direction = 0, speed = 0;  // the kick's way (degrees off the body) and the ball's speed
  int cycles = 0;                   // until the ball is met (a shot: 0)
  Spot at{};                        // where it is met, or aimed at (ours)
  Spot velocity{};                  // the ball's as it leaves (ours)
  int receiver = 0;                 // a pass's (or a clearance's teammate), by uniform number
  double value = 0;                 // the evaluator's score
};

// Which moves a caller allows.
struct MoveKinds {
  bool shots = false, passes = false, dribbles = false, holds = false, clears = false;
};

// Every candidate of those kinds that can be played from here, scored.
std::vector<BallMove> candidates(const Situation& s, MoveKinds kinds);
// The evaluator: what a move is worth to the team (higher is better).
double evaluate(const Situation& s, const BallMove& move);
// The best candidate of those kinds, if any.
std::optional<BallMove> plan(const Situation& s, MoveKinds kinds);
void play(const Situation& s, Memory& m, const BallMove& move, rcss::Commands& out);

struct Shot {
  Spot at;
  double margin;  // metres the keeper would be short of reaching it
};
// The point of their goal line their goalkeeper is furthest from reaching in time.
Shot shot_target(const Situation& s);
// Whether to shoot: near their goal always, from further out when the keeper cannot get there.
bool shot_on(const Situation& s);
// Whether a teammate at `at` meets a kicked ball at `p` after `cycles` of roll.
bool meets_in_time(const Situation& s, Spot at, Spot p, int cycles);
// Shoot when a shot is on, else pass, else clear: the ball at the feet at a set play, in our
// third, or when the rule set sends nothing.
void take_kick(const Situation& s, Memory& m, rcss::Commands& out);

}  // namespace team
