#include <algorithm>

#include "team/roles/roles.hpp"

namespace team {
namespace {
constexpr double kForwardLead = 10;  // metres ahead of a ball in their half that forwards go
}  // namespace

// In their half a forward goes ahead of the ball, where a pass can find it near their goal,
// rather than mark an opponent behind; in ours it plays as the backs do.
bool forward(const Situation& s, Memory& m, rcss::Commands& out, bool barred) {
  if (s.ball.x <= 0) return back(s, m, out, barred);
  m.count(Duty::Support);
  Spot spot = s.f.spot(s.unum, s.ball);
  spot.x = std::max(spot.x, std::min(s.ball.x + kForwardLead, rcss::kPitchHalfLength - 12));
  hold(s, spot, out, 1.5);
  return true;
}

}  // namespace team
