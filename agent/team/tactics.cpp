#include "team/tactics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace team {
namespace {

using rcss::PlayMode;
using rcss::Spot;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kBallForget = 30;    // cycles after which an unseen ball's place is not trusted
constexpr int kMateMemory = 20;    // cycles a teammate is believed where it was seen
constexpr double kMargin = 1.0;    // metres: nearer than a teammate by less still chases
constexpr double kKeepAway = 10;   // metres from the ball on their set plays (the rules say 9.15)
constexpr double kShotRange = 30;  // metres from their goal: shoot rather than pass
constexpr double kAreaX = -rcss::kPitchHalfLength + 16.5, kAreaY = 20.16;  // our penalty area

double distance(Spot a, Spot b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool in_our_area(Spot p) { return p.x < kAreaX && std::abs(p.y) < kAreaY; }

}  // namespace

// This cycle's facts, all in our coordinates (our goal at x = -52.5).
struct Tactics::View {
  const rcss::WorldModel& w;
  double s;  // +1 on the left, -1 on the right: ours = s * global
  int unum;
  Spot me;
  double body;  // global body direction
  bool ball_known;
  Spot ball;
  double ball_distance, ball_direction;  // direction relative to the body
  bool kickable;

  explicit View(const rcss::WorldModel& world)
      : w(world), s(world.side() == rcss::Side::Right ? -1 : 1), unum(world.unum()) {
    const rcss::Estimate& e = w.pose();
    me = {s * e.x, s * e.y};
    body = e.body;
    const auto b = w.ball_now();
    ball_known = e.valid && b && w.ball_age() <= kBallForget;
    ball = b ? Spot{s * b->x, s * b->y} : Spot{};
    const skills::Senses senses = w.senses();
    kickable = senses.ball_kickable;
    ball_distance = distance(me, ball);
    ball_direction = direction_to(ball);
    if (senses.percept.ball_visible) {  // this cycle's view beats the estimate
      ball_distance = senses.percept.ball_distance;
      ball_direction = senses.percept.ball_direction;
    }
  }
  // The direction of `p` (ours) relative to the body, degrees.
  double direction_to(Spot p) const {
    return rcss::normalize_deg(std::atan2(s * (p.y - me.y), s * (p.x - me.x)) / kDeg - body);
  }
  bool our(rcss::Side side) const { return side == w.side(); }
};

Role Tactics::count(Role r) {
  role_ = r;
  switch (r) {
    case Role::Chaser: ++stats_.chaser; break;
    case Role::Support: ++stats_.support; break;
    case Role::Keeper: ++stats_.keeper; break;
    case Role::Taker: ++stats_.taker; break;
    case Role::KeepAway: ++stats_.keep_away; break;
    case Role::Search: ++stats_.search; break;
    case Role::Setup: break;
  }
  return r;
}

Spot Tactics::kick_off_spot(const rcss::WorldModel& w) {
  const rcss::RefereeCall mode = w.play_mode();
  bool ours = false;
  if (mode.mode == PlayMode::Goal) {
    ours = mode.side != w.side();  // the team that conceded kicks off
  } else {
    // the referee's rule: left kicks off at the start of even halves, right of odd ones
    const int half = w.half_time_cycles();
    const bool left = half <= 0 || (w.time() / half) % 2 == 0;
    ours = left == (w.side() == rcss::Side::Left);
  }
  const int u = std::clamp(w.unum(), 1, kTeamSize);
  if (ours && u == f_->kick_off_taker()) return {-0.7, 0};  // the ball is kickable from here
  return f_->home[static_cast<std::size_t>(u)];
}

bool Tactics::take(const rcss::WorldModel& w, rcss::Commands& out) {
  const View v(w);
  if (catch_ban_ > 0) --catch_ban_;
  const PlayMode m = w.play_mode().mode;
  if (m == PlayMode::BeforeKickOff || m == PlayMode::Goal) {  // placed already: face the centre
    count(Role::Setup);
    if (std::abs(v.direction_to({0, 0})) > 10) out.turn(v.direction_to({0, 0}));
    return true;
  }
  if (!v.ball_known) {
    count(Role::Search);
    out.turn(60);
    return true;
  }
  if (m != PlayMode::PlayOn) return set_play(v, out);
  if (v.unum == f_->goalkeeper) return keeper(v, out);
  if (nearest(v, false)) {
    count(Role::Chaser);
    return false;  // the rule set plays
  }
  count(Role::Support);
  hold(v, f_->spot(v.unum, v.ball), out);
  return true;
}

void Tactics::idle(const rcss::WorldModel& w, rcss::Commands& out) {
  const View v(w);
  if (!v.ball_known) {
    out.turn(60);
  } else if (v.kickable) {
    take_kick(v, out);
  } else if (std::abs(v.ball_direction) > 10) {
    out.turn(v.ball_direction);
  } else {
    out.dash(0, 100);
  }
}

// Is this player its team's nearest to the ball, as far as it knows?
bool Tactics::nearest(const View& v, bool with_keeper) const {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || (u == f_->goalkeeper && !with_keeper)) continue;
    const rcss::Mate& mate = v.w.mate(u);
    const Spot at = mate.seen_step >= 0 && v.w.step() - mate.seen_step <= kMateMemory
                        ? Spot{v.s * mate.at.x, v.s * mate.at.y}
                        : f_->spot(u, v.ball);
    if (distance(at, v.ball) + kMargin < v.ball_distance) return false;
  }
  return true;
}

// Go to `spot` and, once there, face the ball.
void Tactics::hold(const View& v, Spot spot, rcss::Commands& out) const {
  const double d = distance(v.me, spot);
  if (d < 1.5) {
    if (std::abs(v.ball_direction) > 20) out.turn(v.ball_direction);
    return;
  }
  const double dir = v.direction_to(spot);
  if (std::abs(dir) > std::max(10.0, std::atan2(1.0, d) / kDeg)) {
    out.turn(dir);
    return;
  }
  // a walk to save stamina unless the spot is far
  const double power = v.w.stamina() < 3500 ? 30 : d > 10 ? 80 : 50;
  out.dash(0, power);
}

bool Tactics::set_play(const View& v, rcss::Commands& out) {
  const rcss::RefereeCall call = v.w.play_mode();
  const PlayMode m = call.mode;
  // after offside and fouls the side named is the offender: the other side takes the kick
  const rcss::Side taker_side =
      m == PlayMode::Offside || m == PlayMode::Foul ? static_cast<rcss::Side>(-static_cast<int>(call.side))
                                                    : call.side;
  const bool kick = m == PlayMode::KickOff || m == PlayMode::KickIn || m == PlayMode::FreeKick ||
                    m == PlayMode::CornerKick || m == PlayMode::GoalKick || m == PlayMode::GoalieCatch ||
                    m == PlayMode::Offside || m == PlayMode::Foul;
  if (!kick) {  // half time, time up, a drop ball about to be play on
    count(Role::Setup);
    return true;
  }
  const bool keeper_kicks = m == PlayMode::GoalKick || m == PlayMode::GoalieCatch ||
                            (m == PlayMode::FreeKick && in_our_area(v.ball) && f_->goalkeeper > 0);
  if (v.our(taker_side)) {
    const bool mine = m == PlayMode::KickOff ? v.unum == f_->kick_off_taker()
                      : keeper_kicks         ? v.unum == f_->goalkeeper
                                             : v.unum != f_->goalkeeper && nearest(v, false);
    if (mine) {
      count(Role::Taker);
      if (v.kickable) {
        take_kick(v, out);
      } else if (std::abs(v.ball_direction) > 10) {
        out.turn(v.ball_direction);
      } else {
        out.dash(0, v.ball_distance > 3 ? 100 : 40);
      }
      return true;
    }
  }
  Spot spot = v.unum == f_->goalkeeper ? f_->home[static_cast<std::size_t>(v.unum)] : f_->spot(v.unum, v.ball);
  if (!v.our(taker_side)) {  // keep away from their kick
    count(Role::KeepAway);
    const double d = distance(spot, v.ball);
    if (d < kKeepAway) {
      const double dx = d > 0.1 ? (spot.x - v.ball.x) / d : -1, dy = d > 0.1 ? (spot.y - v.ball.y) / d : 0;
      spot = {v.ball.x + kKeepAway * dx, v.ball.y + kKeepAway * dy};
    }
  } else {
    count(Role::Support);
  }
  hold(v, spot, out);
  return true;
}

// Shoot when near their goal, else pass to the teammate furthest forward within reach, else
// kick long toward their goal.
void Tactics::take_kick(const View& v, rcss::Commands& out) {
  const Spot goal{rcss::kPitchHalfLength, 0};
  Spot target = goal;
  double power = 100;
  if (distance(v.ball, goal) > kShotRange) {
    double best = v.ball.x + 3;
    for (int u = 1; u <= kTeamSize; ++u) {
      if (u == v.unum || u == f_->goalkeeper) continue;
      const rcss::Mate& mate = v.w.mate(u);
      const Spot at = mate.seen_step >= 0 && v.w.step() - mate.seen_step <= kMateMemory
                          ? Spot{v.s * mate.at.x, v.s * mate.at.y}
                          : f_->spot(u, v.ball);
      const double d = distance(at, v.ball);
      if (d > 5 && d < 30 && at.x > best) {
        best = at.x;
        target = at;
        power = std::min(100.0, 2.6 * d + 15);  // ~ the speed that rolls the ball there
      }
    }
  }
  out.kick_at(v.direction_to(target), power);
}

bool Tactics::keeper(const View& v, rcss::Commands& out) {
  count(Role::Keeper);
  if (in_our_area(v.ball)) {
    if (v.ball_distance < v.w.catchable_length() - 0.1 && catch_ban_ == 0) {
      out.catch_ball(v.ball_direction);
      catch_ban_ = 6;  // the server bans catches for catch_ban_cycle (5) after any try
      ++stats_.catch_tries;
      return true;
    }
    if (nearest(v, true)) {
      if (keeper_rules_) return false;
      if (v.kickable) {
        take_kick(v, out);
      } else if (std::abs(v.ball_direction) > 10) {
        out.turn(v.ball_direction);
      } else {
        out.dash(0, 100);
      }
      return true;
    }
  }
  // between the ball and the middle of the goal, further out as the ball comes nearer
  const Spot goal{-rcss::kPitchHalfLength, 0};
  const double d = std::max(distance(v.ball, goal), 0.1);
  const double out_by = std::clamp(d * 0.15, 1.5, 6.0);
  hold(v, {goal.x + out_by * (v.ball.x - goal.x) / d, goal.y + out_by * (v.ball.y - goal.y) / d}, out);
  return true;
}

}  // namespace team
