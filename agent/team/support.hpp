// Getting open: where a player off the ball stands while we have it, so that the player at the
// ball has a pass to play rather than a clearance (most balls we won in our third were cleared
// or tackled loose at the first touch: docs/results/holding.md).
#pragma once

#include <optional>
#include <vector>

#include "team/situation.hpp"

namespace team {

// Of the spots within 6 m of `place` (its place in the shape; none upfield of `most_x`),
// the nearest to `place` to which a pass from where we meet the ball rolls clear of every
// opponent seen lately, or, with none clear, the most nearly clear; `place` itself when the ball
// is out of a pass's range.
Spot support_spot(const Situation& s, Spot place, std::optional<double> most_x = std::nullopt);

// How clear of every opponent in `them` a pass from `from` to a teammate at `to` rolls until
// the teammate meets it, in metres (negative: one gets to it first), at the best of the
// planner's through-pass speeds, kicked `delay` cycles from now; a margin at or below `floor` is
// returned as `floor` (the search stops there).
double lane_margin(const Situation& s, const std::vector<Threat>& them, Spot from, Spot to, int delay,
                   double floor = -1e9);

}  // namespace team
