// The roles a team player plays in play on, one file each: the goalkeeper, the player at the
// ball (whatever its role in the formation), and off the ball the backs (the formation's
// defenders and midfielders) and the forwards. Each returns true when it gave this cycle's
// command, false to let the evolved rule set play it.
#pragma once

#include "team/actions.hpp"

namespace team {

// The goalkeeper; `plays_rules`: a ball in its area that it cannot catch is the rule set's.
bool keeper(const Situation& s, Memory& m, rcss::Commands& out, bool plays_rules);
// The field player nearest the ball: the ball at its feet is the planner's short of their final
// third (cleared, passed, dribbled, held or kept) and when pressed or in range to shoot; in their
// final third it is the rule set's. `rules_shoot`: the rule set has Shoot rules, and holds the
// ball in their final third, pressed or not.
bool on_ball(const Situation& s, Memory& m, rcss::Commands& out, bool rules_shoot);
// A player a teammate said it passed to: meets the ball, or goes to the receive point while it
// does not see the ball.
bool receive(const Situation& s, Memory& m, rcss::Commands& out);
// Defenders and midfielders off the ball: close the ball down goal side, mark, hold the spot.
bool back(const Situation& s, Memory& m, rcss::Commands& out, bool barred);
// Forwards off the ball: ahead of a ball in their half, else as the backs.
bool forward(const Situation& s, Memory& m, rcss::Commands& out, bool barred);

// Close the ball down from goal side: `lane` 0 on its way to the middle of our goal, 1 to the
// nearer post.
bool cover(const Situation& s, Memory& m, rcss::Commands& out, int lane);
// Stand goal side of the opponent this player marks, if it marks one.
bool mark(const Situation& s, Memory& m, rcss::Commands& out);

}  // namespace team
