#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "team/planner.hpp"
#include "team/roles/roles.hpp"
#include "team/support.hpp"

namespace team {
namespace {
constexpr double kCover = 1.5;    // metres goal-side of the ball for the one closing it down
constexpr double kMaxLead = 5;    // cycles of the ball's roll to run ahead of
constexpr double kOnSpot = 0.8;   // metres: a cover this near its spot is on it
constexpr double kSideStep = 5;   // metres: nearer, a dash aside beats a turn
constexpr double kPost = 6.5;     // metres from the middle of the goal: just inside a post
constexpr double kMarkZone = 25;  // metres from a player's spot: opponents it may mark
constexpr double kMarkGap = 1.5;  // metres goal-side of the opponent marked
constexpr double kMarkAhead = 5;  // metres: opponents further upfield of the ball are not marked
}  // namespace

// Close the ball down from goal side, and clear it once at the feet: the first (`lane` 0) on
// the ball's way to the middle of our goal, the second on its way to the nearer post.
bool cover(const Situation& s, Memory& m, rcss::Commands& out, int lane) {
  m.count(Duty::Cover);
  if (s.kickable) {
    take_kick(s, m, out);
    return true;
  }
  const Spot goal{-rcss::kPitchHalfLength, lane == 0 ? 0.0 : (s.ball.y < 0 ? -kPost : kPost)};
  // ahead of the ball by what it rolls while this player runs there (at about a metre a cycle)
  const double lead = std::min(distance(s.me, s.ball), kMaxLead);
  const Spot ahead{s.ball.x + s.ball_v.x * lead, s.ball.y + s.ball_v.y * lead};
  const Spot spot = toward(ahead, goal, std::min(lane == 0 ? kCover : 2 * kCover, distance(ahead, goal) / 2));
  const double d = distance(s.me, spot);
  if (lane == 0 && d < kOnSpot)  // in the ball's way: go at it
    go_to_ball(s, out, 100);
  else if (d < kOnSpot)
    hold(s, spot, out, kOnSpot);
  else if (d < kSideStep)  // near, a dash aside beats a turn that the dribble's next kick undoes
    out.dash_at(s.direction_to(spot), 100);
  else  // at full speed: sidesteps (at 40% of a dash) fall behind a dribbler
    run(s.direction_to(spot), 100, out);
  return true;
}

// Every field player marks, standing between its opponent and the point halfway from our goal
// to the ball: with the ball near our goal, goal side and in the way of a pass to it; with the
// ball far upfield, on the ball's side of it (a marker straight goal side conceded 13.5 goals
// a match over 8 full matches, this one 13.1, with 18% fewer shots from within 20 m). The ball
// is in our half nearly all the time against a base team, where forwards that only held their
// spots did little (13.5 with forwards marking, 15.0 without).
// Who marks whom is a matching every player computes alike, from the formation spots (shifted
// toward the ball) and the opponents it has seen lately in our half: the nearest spot and
// opponent first, then the nearest of the rest, each once, within kMarkZone. (Taking for each
// spot the nearest opponent whose nearest spot it is left every second opponent of a crowded
// zone free.) The opponent at the ball is left to the chaser and the cover.
bool mark(const Situation& s, Memory& m, rcss::Commands& out) {
  if (s.unum == s.f.goalkeeper) return false;
  std::vector<Spot> them;
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = s.opponent(o, kOpponentMemory);
    // one well upfield of the ball can only take it back: the line holds goal side instead
    if (seen && seen->x <= 0 && seen->x < s.ball.x + kMarkAhead && distance(*seen, s.ball) >= 3)
      them.push_back(*seen);
  }
  std::vector<std::pair<int, Spot>> us;  // markers and their spots
  for (int u = 1; u <= kTeamSize; ++u)
    if (u != s.f.goalkeeper) us.emplace_back(u, s.f.spot(u, s.ball));
  std::optional<Spot> marked;
  while (!marked) {
    std::size_t bi = 0, bj = 0;
    double nearest = kMarkZone;
    for (std::size_t i = 0; i < us.size(); ++i)
      for (std::size_t j = 0; j < them.size(); ++j)
        if (const double d = distance(us[i].second, them[j]); d < nearest) {
          nearest = d;
          bi = i;
          bj = j;
        }
    if (nearest >= kMarkZone) break;
    if (us[bi].first == s.unum) marked = them[bj];
    us.erase(us.begin() + static_cast<std::ptrdiff_t>(bi));
    them.erase(them.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  if (!marked) return false;
  m.count(Duty::Mark);
  const Spot between{(s.ball.x - rcss::kPitchHalfLength) / 2, s.ball.y / 2};
  hold(s, toward(*marked, between, kMarkGap), out, 0.7);
  return true;
}

// In our half the nearest of those between the ball and our goal closes it down from there
// (the next of them blocks the way to the post nearer the ball, a little further back). With
// the ball ours the midfielders get open near their places; the defenders, and everyone while
// it is theirs, mark or hold their places.
bool back(const Situation& s, Memory& m, rcss::Commands& out, bool barred) {
  if (!barred && s.ball.x < 0 && s.me.x < s.ball.x - 1 && s.goal_side_rank <= 1)
    return cover(s, m, out, s.goal_side_rank);
  const bool ours = s.ours(), open = ours && s.f.role(s.unum) != Role::Defender;
  if (!open && mark(s, m, out)) return true;
  m.count(Duty::Support);
  const Spot place = s.f.place(s.unum, s.ball, ours);
  hold(s, open ? support_spot(s, place) : place, out, 1.5);
  return true;
}

}  // namespace team
