#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "team/roles/roles.hpp"
#include "team/support.hpp"

namespace team {
namespace {
constexpr double kForwardLead = 10;  // metres ahead of the ball that forwards go
constexpr double kOnside = 1;        // metres behind our offside line a forward waits
constexpr double kBackLine = 8;      // metres: their players this near the offside line form their back line
constexpr double kGapEdge = 30;      // metres from the middle: the widest a gap's side goes

// The middle of the gap in their back line nearest `y`: between two of their players seen
// lately near our offside line, or between one and the touch line's side.
double gap_nearest(const Situation& s, double y) {
  std::vector<double> line{-kGapEdge, kGapEdge};
  for (int o = 1; o <= kTeamSize; ++o)
    if (const std::optional<Spot> at = s.opponent(o, kOpponentMemory);
        at && std::abs(at->x - s.offside_line) < kBackLine && std::abs(at->y) < kGapEdge)
      line.push_back(at->y);
  if (line.size() == 2) return y;  // their back line unseen
  std::sort(line.begin(), line.end());
  double best = y, nearest = 1e9;
  for (std::size_t i = 1; i < line.size(); ++i)
    if (const double mid = (line[i - 1] + line[i]) / 2; std::abs(mid - y) < nearest) {
      nearest = std::abs(mid - y);
      best = mid;
    }
  return best;
}
}  // namespace

// When we have the ball (our quickest gets to it first) or it is in their half, a forward goes
// ahead of it, where a pass can find it, but stays onside just behind their last defender, in
// the gap of their back line nearest its spot (as far as it has seen or heard them), getting open
// near there; else it plays as the backs do.
bool forward(const Situation& s, Memory& m, rcss::Commands& out, bool barred) {
  const bool ours = s.ours();
  if (s.ball.x <= 0 && !ours) return back(s, m, out, barred);
  m.count(Duty::Support);
  Spot spot = s.f.place(s.unum, s.ball, ours);
  spot.x = std::max(spot.x, std::min(s.ball.x + kForwardLead, rcss::kPitchHalfLength - 12));
  std::optional<double> onside;
  if (s.line_known) onside = s.offside_line - kOnside;
  if (onside) spot.x = std::min(spot.x, *onside);
  if (ours) spot = support_spot(s, {spot.x, gap_nearest(s, spot.y)}, onside);
  hold(s, spot, out, 1.5);
  return true;
}

}  // namespace team
