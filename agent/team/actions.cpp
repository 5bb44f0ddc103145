#include "team/actions.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace team {
namespace {
constexpr double kLayRoom = 3.5;      // metres: with no opponent this near the ball, a kick may take two
constexpr double kKickShort = 0.4;    // metres a cycle: two kicks must gain this over one
constexpr double kSideStep = 5;       // metres: nearer spots are reached facing the ball
constexpr double kTacklePush = 2.7;   // metres a cycle: tackle_power_rate * max_tackle_power
constexpr double kTackleGain = 0.8;   // metres a cycle upfield: a weaker push leaves them the ball
constexpr double kRecoveryDash = 40;  // about stamina_inc_max (45): a dash that costs no more
constexpr double kNearBall = 15;      // metres

// The fastest a kick of at most `max_accel` sends off along (ux, uy) a ball rolling at (bx, by),
// capped at `cap`; none if the kick cannot even cancel the roll across that way.
std::optional<double> fastest_departure(double max_accel, double bx, double by, double ux, double uy,
                                        double cap) {
  const double along = ux * bx + uy * by, across2 = bx * bx + by * by - along * along;
  const double room = max_accel * max_accel - across2;
  if (room < 0) return std::nullopt;
  return std::clamp(along + std::sqrt(room), 0.0, cap);  // 0: it can only be stopped
}

// The speed a second kick sends toward `to` a ball laid at `spot` by one kick this cycle: it
// still rolls the lay's way at the ball's decay of the lay's speed, and the kick rate is that
// of the spot relative to the body at `next`, where it is next cycle.
double lay_speed(const Situation& s, Spot next, Spot spot, Spot to, double speed) {
  const double rate = s.w.kick_rate(distance(next, spot), s.bearing(next, spot));
  const double max_accel = std::min(100 * rate, s.w.ball_accel_max());
  const double bx = s.decay * (spot.x - s.ball.x), by = s.decay * (spot.y - s.ball.y);
  const double len = std::max(distance(spot, to), 0.1);
  const double ux = (to.x - spot.x) / len, uy = (to.y - spot.y) / len;
  return fastest_departure(max_accel, bx, by, ux, uy, std::min(speed, s.w.ball_speed_max())).value_or(0);
}

struct Lay {
  Spot at;       // where the first kick lays the ball
  double speed;  // the speed the second sends it off at
};
// Of the spots ahead of the body next cycle that one kick can lay the ball on, the one from
// which a second kick sends it fastest toward `to`, if any.
std::optional<Lay> lay_spot(const Situation& s, Spot to, double speed) {
  const Spot next = next_place(s);
  std::optional<Lay> best;
  for (const double r : {0.5, 0.7})
    for (double a = -60; a <= 60; a += 15) {
      const double heading = (s.body + a) * kDeg;  // global: a step that way is s times it in ours
      const Spot spot{next.x + s.s * r * std::cos(heading), next.y + s.s * r * std::sin(heading)};
      if (!plan_kick(s, s.bearing(s.ball, spot), distance(s.ball, spot)).exact) continue;
      if (const double sp = lay_speed(s, next, spot, to, speed); !best || sp > best->speed)
        best = Lay{spot, sp};
    }
  return best;
}
}  // namespace

Spot next_place(const Situation& s) {
  const double mine =
      ((s.w.body().has_speed_direction ? s.w.body().speed_direction : 0) + s.w.pose().head()) * kDeg;
  return {s.me.x + s.s * s.w.speed() * std::cos(mine), s.me.y + s.s * s.w.speed() * std::sin(mine)};
}

void Memory::count(Duty d) {
  duty = d;
  switch (d) {
    case Duty::Chaser: ++stats.chaser; break;
    case Duty::Receiver: ++stats.receiver; break;
    case Duty::Support: ++stats.support; break;
    case Duty::Keeper: ++stats.keeper; break;
    case Duty::Taker: ++stats.taker; break;
    case Duty::KeepAway: ++stats.keep_away; break;
    case Duty::Search: ++stats.search; break;
    case Duty::Cover: ++stats.cover; break;
    case Duty::Mark: ++stats.mark; break;
    case Duty::Frozen: ++stats.frozen; break;
    case Duty::Setup: break;
  }
}

// A kick adds to the ball's velocity, weakened by where the ball lies (WorldModel::kick_rate):
// a kick aimed straight at where it should go sends a rolling ball elsewhere.
Kick plan_kick(const Situation& s, double dir, double speed) {
  const double rate = s.w.kick_rate();
  const double max_accel = std::min(100 * rate, s.w.ball_accel_max());
  // the ball's velocity now, in the body's frame (x ahead, y to the right)
  const double gx = s.s * s.ball_v.x, gy = s.s * s.ball_v.y, b = s.body * kDeg;
  const double bx = gx * std::cos(b) + gy * std::sin(b), by = -gx * std::sin(b) + gy * std::cos(b);
  const double ux = std::cos(dir * kDeg), uy = std::sin(dir * kDeg);
  const double cap = std::min(speed, s.w.ball_speed_max());
  const std::optional<double> fastest = fastest_departure(max_accel, bx, by, ux, uy, cap);
  // exact only at the speed asked: passes planned at a speed one kick could not give left at
  // 1.9 m a cycle where 2.8 was asked, and were taken (docs/results/passes.md)
  Kick k{fastest.value_or(0), 0, 0, fastest && *fastest >= cap - 1e-9};
  const double leaves = fastest.value_or(cap);  // none that way: the kick tries the speed asked
  const double ax = leaves * ux - bx, ay = leaves * uy - by, accel = std::hypot(ax, ay);
  k.power = std::min(accel, max_accel) / rate;
  k.direction = std::atan2(ay, ax) / kDeg;
  return k;
}

void kick_to(const Situation& s, double dir, double speed, rcss::Commands& out) {
  const Kick k = plan_kick(s, dir, speed);
  out.kick_at(k.direction, k.power);
}

// A ball lying beside or behind the body leaves at little more than half the speed of one lying
// just ahead: the first kick lays it just ahead of where the body will be, the second kicks it.
void kick_well(const Situation& s, Memory& m, Spot to, double speed, rcss::Commands& out) {
  ++m.stats.kicks;
  const double dir = s.bearing(s.ball, to);
  const double one = plan_kick(s, dir, speed).speed;
  const bool laid_last = s.w.step() == m.laid_step + 1;
  if (!laid_last && s.w.play_mode().mode == rcss::PlayMode::PlayOn && !s.opponent_near(s.ball, kLayRoom)) {
    if (const std::optional<Lay> lay = lay_spot(s, to, speed); lay && lay->speed > one + kKickShort) {
      const Kick k = plan_kick(s, s.bearing(s.ball, lay->at), distance(s.ball, lay->at));
      m.laid_step = s.w.step();
      ++m.stats.kicks_in_two;
      out.kick_at(k.direction, k.power);
      return;
    }
  }
  kick_to(s, dir, speed, out);
}

void go_to_ball(const Situation& s, rcss::Commands& out, double power) {
  const Situation::Interception to = s.intercept(s.w.kickable_area() - 0.2);
  const double dir = distance(s.me, to.at) < 1 ? s.ball_direction : s.direction_to(to.at);
  if (to.without_turning)
    out.dash_at(dir, power);
  else
    run(dir, power, out);
}

// A turn costs a cycle without moving, so within kRunAngle it dashes that way at once, slower
// by the server's dash rate for the angle (0.8 at 30 degrees).
void run(double dir, double power, rcss::Commands& out) {
  if (std::abs(dir) > kRunAngle)
    out.turn(dir);
  else
    out.dash_at(std::abs(dir) < 3 ? 0 : dir, power);
}

void face_centre(const Situation& s, rcss::Commands& out) {
  if (const double dir = s.direction_to({0, 0}); std::abs(dir) > 10) out.turn(dir);
}

// A near spot is reached by dashing sideways or back while facing the ball, so that the ball
// stays in view.
void hold(const Situation& s, Spot spot, rcss::Commands& out, double close) {
  const double d = distance(s.me, spot);
  const double dir = s.direction_to(spot);
  if (d < close || (d < kSideStep && std::abs(s.ball_direction) > 30)) {
    if (std::abs(s.ball_direction) > 20) out.turn(s.ball_direction);
    return;
  }
  // a walk to save stamina unless the spot is far (or it is the ball's way to our goal)
  const double power = d > 10 || close < 1 ? 100 : 50;
  if (d < kSideStep) {
    out.dash_at(dir, 100);
    return;
  }
  run(dir, power, out);
}

// In our half only, at the server's odds (rcss::TackleParams); a tackle, won or lost, then
// holds the player for tackle_cycles (10). Its push is tackle_power_rate * max_tackle_power *
// (1 - |dir| / 180) * (1 - 0.5 |ball's direction| / 180), nothing backward, added to the
// ball's velocity: the direction that sends it furthest upfield.
// A ball at an opponent's feet outside our third is tackled as a foul while this player has no
// card: it succeeds more often, and when it does neither the tackler nor (for foul_cycles) the
// opponent can move; the referee calls half of them, a free kick for them where it happened and
// perhaps a card. Nearer our goal that free kick is a chance for them (docs/results/fouls.md).
bool tackle(const Situation& s, Memory& m, rcss::Commands& out, double fails, bool contested) {
  if (s.kickable || s.ball.x > 0 || s.w.ball_age() > 1) return false;
  if (contested && !s.opponent_near(s.ball, kHeld)) return false;
  const double a = s.ball_direction * kDeg;
  const double ahead = s.ball_distance * std::cos(a), aside = s.ball_distance * std::sin(a);
  if (ahead <= 0) return false;
  const bool foul = !s.w.booked() && s.ball.x > -kFinalThird && s.opponent_near(s.ball, s.w.kickable_area());
  if (1 - s.w.tackle().chance(ahead, aside, foul) > fails) return false;
  double best_dir = 0, best_x = -1e9;
  for (double dir = -90; dir <= 90; dir += 5) {
    const double push =
        kTacklePush * (1 - std::abs(dir) / 180) * (1 - 0.5 * std::abs(s.ball_direction) / 180);
    const double x = s.ball_v.x + push * s.s * std::cos((s.body + dir) * kDeg);  // our x after the push
    if (x > best_x) {
      best_x = x;
      best_dir = dir;
    }
  }
  if (contested && best_x < kTackleGain) return false;
  ++m.stats.tackles;
  m.stats.fouls += foul ? 1 : 0;
  out.tackle(best_dir, foul);
  return true;
}

// rcssserver cuts a player's effort once its stamina falls below effort_dec_thr (30% of 8000),
// and stops its recovery once the half's stamina capacity is spent, which full-power dashes do
// in a third of a half. So below a reserve a player walks at the pace its stamina recovers;
// near the ball or our goal it runs at full power; else no harder than what is left of the
// half's capacity allows on average.
double dash_limit(const Situation& s) {
  const double stamina = s.w.stamina();
  if (stamina < kStaminaReserve) return kRecoveryDash;
  if (s.ball_distance < kNearBall || s.ball.x < kPressLine) return 100;
  const int half = s.w.half_time_cycles();
  const double capacity = s.w.body().capacity;
  if (half <= 0 || capacity < 0) return 100;  // no halves, or a server without capacity
  const int left = std::max(half - s.w.time() % half, 1);
  return std::clamp((capacity + stamina - kStaminaReserve) / left, kRecoveryDash, 100.0);
}

}  // namespace team
