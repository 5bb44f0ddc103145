// Set plays (kick-offs, kick-ins, free kicks, corners, goal kicks, the goalkeeper's free kick
// after a catch): who takes ours and when, and where the others stand.
#pragma once

#include "team/actions.hpp"

namespace team {

// This cycle's command in any play mode but play on, before kick-off and after goals.
bool set_play(const Situation& s, Memory& m, rcss::Commands& out);

}  // namespace team
