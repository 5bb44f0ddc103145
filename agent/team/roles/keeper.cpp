#include <algorithm>
#include <cmath>

#include "team/planner.hpp"
#include "team/roles/roles.hpp"

namespace team {
namespace {
constexpr double kMaxCatchAngle = 90;       // degrees: rcssserver 19 clamps catches to +-90 of the body
constexpr double kKeeperRush = 4;           // metres: a held ball this near is still the keeper's
constexpr double kKeeperWait = 0.5;         // metres: a keeper this near where it catches the ball waits
constexpr double kCatchAside = 0.45;        // metres: half catchable_area_w, less the see's noise
constexpr double kKeeperTackleFails = 0.5;  // a shot that would pass the keeper is worth more
constexpr double kGoalAreaX = -rcss::kPitchHalfLength + 5.5, kGoalAreaY = 9.16;  // our goal area
}  // namespace

bool keeper(const Situation& s, Memory& m, rcss::Commands& out, bool plays_rules) {
  m.count(Duty::Keeper);
  const bool in_area = in_our_area(s.ball);
  // the back-pass rule: a ball a teammate played last is kicked, not caught
  const bool may_catch = s.w.last_touch() != rcss::WorldModel::Touch::Mate;
  // a catch is sure within catchable_length and may fail out to catchable_length_max (a failed
  // one bans catches for 5 cycles): a ball not surely catchable next cycle is tried now
  const Spot next{s.ball.x + s.ball_v.x, s.ball.y + s.ball_v.y};
  const double sure = s.w.catchable_length() - 0.1;
  const bool now_or_never = distance(s.me, next) > sure;
  const bool catchable =
      s.ball_distance < sure || (now_or_never && s.ball_distance < s.w.catchable_length_max() - 0.1);
  if (in_area && may_catch && catchable && m.catch_ban == 0) {
    // the server clamps the catch to the body's front half; its area, catchable_area_w (1 m)
    // wide, still takes a ball a little behind the side
    const double dir = std::clamp(s.ball_direction, -kMaxCatchAngle, kMaxCatchAngle);
    if (std::abs(s.ball_distance * std::sin((s.ball_direction - dir) * kDeg)) > kCatchAside) {
      out.turn(s.ball_direction);
      return true;
    }
    out.catch_ball(dir);
    m.catch_ban = 6;  // the server bans catches for m.catch_bancycle (5) after any try
    ++m.stats.catch_tries;
    return true;
  }
  if (in_area && s.kickable) {
    if (plays_rules) return false;
    take_kick(s, m, out);
    return true;
  }
  // a shot out of catching reach now and past it by the next cycle is tackled away if the odds
  // are fair: a tackle reaches further ahead than a catch
  if (in_area && s.ball_v.x < -1 && distance(s.me, next) > s.w.catchable_length_max() &&
      tackle(s, m, out, kKeeperTackleFails, false))
    return true;
  // a loose ball in the area, one rolling into it, and one at an opponent's feet close by in
  // the goal area are the keeper's; a ball an opponent holds elsewhere is left to the defence,
  // since running at it would open the goal to a shot
  const Situation::Interception catching = s.intercept(s.w.catchable_length() - 0.2);
  const Spot to = catching.at;
  const bool rolling_in = s.ball_v.x < -1 && in_our_area(to);
  const bool loose = !s.opponent_near(s.ball, kHeld);
  const bool in_goal_area = s.ball.x < kGoalAreaX && std::abs(s.ball.y) < kGoalAreaY;
  // a dribbler's ball is loose between its kicks: the keeper that runs at one it cannot reach
  // first leaves the goal open to the shot that follows
  const bool first = s.heading_in() || s.first_there(catching.at, catching.cycles);
  if (first && ((in_area && loose) || (in_goal_area && s.ball_distance < kKeeperRush) || rolling_in)) {
    if (plays_rules && !rolling_in) return false;
    const double dist = distance(s.me, to);
    if (dist < kKeeperWait) {  // on the ball's way already: running at it would let it pass
      if (std::abs(s.ball_direction) > 60) out.turn(s.ball_direction);
      return true;
    }
    const double dir = s.direction_to(to);
    if (catching.without_turning)
      out.dash_at(dir, 100);
    else
      run(dir, 100, out);
    return true;
  }
  // on the line that halves the angle the goal makes at the ball, a little out as the ball
  // comes nearer (nearer the ball, the goal's angle is smaller)
  const Spot post_a{-rcss::kPitchHalfLength, -rcss::kGoalHalfWidth},
      post_b{-rcss::kPitchHalfLength, rcss::kGoalHalfWidth};
  const double da = std::max(distance(s.ball, post_a), 0.1), db = std::max(distance(s.ball, post_b), 0.1);
  const double bx = (post_a.x - s.ball.x) / da + (post_b.x - s.ball.x) / db;
  const double by = (post_a.y - s.ball.y) / da + (post_b.y - s.ball.y) / db;
  // where the halving line meets the goal line
  const double gy =
      std::abs(bx) < 1e-6 ? s.ball.y : s.ball.y + by * (-rcss::kPitchHalfLength - s.ball.x) / bx;
  const Spot line{-rcss::kPitchHalfLength, std::clamp(gy, -rcss::kGoalHalfWidth, rcss::kGoalHalfWidth)};
  hold(s, toward(line, s.ball, std::clamp(distance(s.ball, line) * 0.2, 1.0, 4.0)), out, 0.7);
  return true;
}

// Whether this player gets to where it meets the ball before every opponent seen lately (at

}  // namespace team
