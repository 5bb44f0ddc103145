#include "team/planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <vector>

namespace team {
namespace {

using rcss::PlayMode;

constexpr double kShotRange = 25;    // metres from their goal: shoot (docs/results/team-matches.md)
constexpr double kLongShot = 30;     // metres from their goal: shoot if the keeper cannot get there
constexpr double kKeeperLag = 1;     // metres: a keeper sees a shot a cycle after the kick
constexpr double kShotAim = 5.6;     // metres from the middle of the goal: the widest aim (a post is at 7.01)
constexpr double kShotSpeed = 2.5;   // metres a cycle: a full-power kick's usual first speed
constexpr double kCatchReach = 1.3;  // metres: a keeper's catch (catchable_area_l 1.2, and the ball)
constexpr double kOpen = 4;          // metres: an opponent this near a pass's way closes it
constexpr double kArrival = 0.8;     // metres a cycle: a pass's speed as it reaches the receiver
constexpr double kShortPass = 20;    // metres: the longest pass of a free kick in our half
constexpr double kShortBack = 5;     // metres toward our goal line a short pass may go
constexpr int kDribbleCycles = 6;    // cycles of roll: a dribble meets its ball within these
constexpr double kDribbleWide = 90;  // degrees off upfield: the widest way a dribble goes
constexpr double kDribbleBack = 1;   // metres: a dribble may lose this much ground
constexpr double kPassMin = 3, kPassMax = 35;  // metres from the ball to a teammate passed to

bool open(const Situation& s, Spot to);

// The open teammate furthest forward within 5-30 m of the ball and ahead of it (at a kick-off,
// behind it too; at a goal kick, outside our area), if any.
std::optional<Spot> pass_target(const Situation& s) {
  const bool kick_off = s.w.play_mode().mode == PlayMode::KickOff;
  const bool goal_kick = s.w.play_mode().mode == PlayMode::GoalKick;
  std::optional<Spot> target;
  double best = kick_off ? -rcss::kPitchHalfLength : s.ball.x + 3;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == s.unum || u == s.f.goalkeeper) continue;
    const Spot at = s.believed(u);
    if (goal_kick && in_our_area(at)) continue;  // a goal kick must leave the area before anyone plays it
    const double d = distance(at, s.ball);
    if (d > 5 && d < 30 && at.x > best && open(s, at)) {
      best = at.x;
      target = at;
    }
  }
  return target;
}

// Of the kicks sending the ball along `ways` (degrees off upfield, ours) at `speeds`, the one
// that `meets` (the ball's place and cycle of roll) says is met within `cycles` furthest
// upfield, gaining more than `least` metres, where none of `them` gets to the ball on its way
// first (beaten_to), nor to the meeting a cycle later.
std::optional<Roll> best_roll(const Situation& s, const std::vector<Threat>& them,
                              const std::vector<double>& ways, std::initializer_list<double> speeds,
                              int cycles, double least, bool pass,
                              const std::function<bool(Spot, int)>& meets) {
  std::optional<Roll> best;
  double best_gain = least;
  for (const double way : ways) {
    const double ux = std::cos(way * kDeg), uy = std::sin(way * kDeg);
    const double dir = s.bearing(s.ball, {s.ball.x + 10 * ux, s.ball.y + 10 * uy});
    for (const double speed : speeds) {
      if (!plan_kick(s, dir, speed).exact) continue;
      double roll = 0, step = speed;
      for (int c = 1; c <= cycles; ++c) {
        roll += step;
        step *= s.decay;
        const Spot p{s.ball.x + roll * ux, s.ball.y + roll * uy};
        if (std::abs(p.x) > rcss::kPitchHalfLength - 1 || std::abs(p.y) > rcss::kPitchHalfWidth - 1 ||
            in_our_area(p) || s.beaten_to(them, p, c, pass))
          break;
        if (!meets(p, c)) continue;
        if (!s.beaten_to(them, p, c + 1, pass) && p.x - s.ball.x > best_gain) {
          best_gain = p.x - s.ball.x;
          best = Roll{dir, speed, c, p, {speed * ux, speed * uy}};
        }
        break;
      }
    }
  }
  return best;
}

// Whether the way from the ball to a teammate at `to` is clear of the opponents seen lately:
// none within kOpen of the receiver, or of the line to it short of the receiver.
bool open(const Situation& s, Spot to) {
  const double len = std::max(distance(s.ball, to), 0.1);
  const double ux = (to.x - s.ball.x) / len, uy = (to.y - s.ball.y) / len;
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = s.opponent(o, kOpponentMemory);
    if (!seen) continue;
    const Spot at = *seen;
    const double along = (at.x - s.ball.x) * ux + (at.y - s.ball.y) * uy;
    const double aside = std::abs(-(at.x - s.ball.x) * uy + (at.y - s.ball.y) * ux);
    if (distance(at, to) < kOpen || (along > 0 && along < len && aside < kOpen * along / len)) return false;
  }
  return true;
}

// The nearest open teammate 5-20 m from the ball, outside our area and no more than 5 m nearer
// our goal line, if any.
std::optional<Spot> short_pass_target(const Situation& s) {
  std::optional<Spot> target;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == s.unum || u == s.f.goalkeeper) continue;
    const Spot at = s.believed(u);
    const double d = distance(at, s.ball);
    if (d > 5 && d < kShortPass && at.x > s.ball.x - kShortBack && !in_our_area(at) && open(s, at) &&
        (!target || d < distance(*target, s.ball)))
      target = at;
  }
  return target;
}

}  // namespace

// Shoot where their goalkeeper is furthest from reaching when a shot is on (`shot`); else pass
// to the open teammate furthest forward within reach (at a kick-off, backward too); else clear
// toward the nearer wing, upfield.
void take_kick(const Situation& s, Memory& m, rcss::Commands& out) {
  if (shot_on(s)) {
    kick_well(s, m, shot_target(s).at, s.w.ball_speed_max(), out);
    return;
  }
  // a field player's free kick or kick-in in our half goes short: helios-base, kept 9.15 m off,
  // reached a long one first (it had the ball next after 37% of our set plays, 14% since)
  const PlayMode mode = s.w.play_mode().mode;
  const bool restart = mode != PlayMode::PlayOn && mode != PlayMode::KickOff && mode != PlayMode::GoalKick;
  if (restart && s.unum != s.f.goalkeeper && s.ball.x < 0) {
    if (const std::optional<Spot> to = short_pass_target(s)) {
      kick_well(s, m, *to, kArrival + (1 - s.decay) * distance(*to, s.ball), out);
      return;
    }
  }
  // in play, a pass that a teammate meets before any opponent seen lately could get to it
  if (mode == PlayMode::PlayOn)
    if (const std::optional<Roll> pass = pass_way(s)) {
      play_pass(s, m, *pass, out);
      return;
    }
  if (const std::optional<Spot> to = pass_target(s)) {
    // slowing to kArrival; a goal kick as fast as it goes, to leave the area before the referee
    // drops the ball (a slow one, taken after the wait, stopped short of the area's edge)
    // a field player's set-play pass too: with one taker, the slower pass conceded 9.5 a match
    // over 8 full matches, this one 8.25 (perhaps the second taker's kick had sped the ball up)
    const bool fast = mode == PlayMode::GoalKick ||
                      (mode != PlayMode::PlayOn && mode != PlayMode::KickOff && s.unum != s.f.goalkeeper);
    kick_well(s, m, *to, fast ? s.w.ball_speed_max() : kArrival + (1 - s.decay) * distance(*to, s.ball), out);
    return;
  }
  const Spot wing{std::min(s.ball.x + 30, rcss::kPitchHalfLength), s.ball.y < 0 ? -28.0 : 28.0};
  kick_well(s, m, wing, s.w.ball_speed_max(), out);
}

// A dribble: the ball kicked a few metres ahead for this player to meet again, the way that
// gains most ground upfield of those where no opponent seen lately could get within a tackle
// of the ball on its way first. The kick is this cycle, so this player has one dash less than
// the ball has cycles of roll.
std::optional<Roll> dribble_way(const Situation& s) {
  const double reach = s.w.kickable_area() - kSureKick;
  static const std::vector<double> ways = [] {
    std::vector<double> w;
    for (double way = -kDribbleWide; way <= kDribbleWide; way += 15) w.push_back(way);
    return w;
  }();
  const std::vector<Threat> them = s.threats(false);
  return best_roll(s, them, ways, {0.6, 0.8, 1.0, 1.2}, kDribbleCycles, -kDribbleBack, false,
                   [&](Spot p, int c) {
                     const double to = s.direction_to(p);
                     const int turns = s.turn_cycles(to);
                     const double run = turns > 0 ? s.dashed(c - 1 - turns) : dash_rate(to) * s.dashed(c - 1);
                     return c - 1 - turns >= 0 && distance(s.me, p) - reach <= run;
                   });
}

void play_pass(const Situation& s, Memory& m, const Roll& pass, rcss::Commands& out) {
  ++m.stats.kicks;
  ++m.stats.passes;
  m.pass = {s.w.step(), pass.receiver, pass.at, s.ball, pass.velocity};
  kick_to(s, pass.direction, pass.speed, out);
}

void play_dribble(const Situation& s, Memory& m, const Roll& dribble, rcss::Commands& out) {
  ++m.stats.kicks;
  ++m.stats.dribbles;
  m.dribble_until = s.w.step() + dribble.cycles;
  kick_to(s, dribble.direction, dribble.speed, out);
}

// A pass: of the kicks toward each field teammate 3-35 m away (where it is believed to be) or
// 5 or 10 degrees aside, at 1.2-2.8 m a cycle, the one that a teammate, turning once and running,
// meets before any opponent seen lately could get to the ball, the furthest upfield of those
// met upfield of the ball.
std::optional<Roll> pass_way(const Situation& s) {
  const double reach = s.w.kickable_area() - kSureKick;
  const std::vector<Threat> them = s.threats(true);
  std::optional<Roll> best;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == s.unum || u == s.f.goalkeeper) continue;
    const Spot at = s.believed(u);
    const double d = distance(at, s.ball);
    if (d < kPassMin || d > kPassMax) continue;
    const double to = std::atan2(at.y - s.ball.y, at.x - s.ball.x) / kDeg;
    const std::optional<Roll> pass =
        best_roll(s, them, {to - 10, to - 5, to, to + 5, to + 10}, {1.2, 1.6, 2.0, 2.4, 2.8},
                  Situation::kHorizon, best ? best->at.x - s.ball.x : 0, true,
                  [&](Spot p, int c) { return distance(at, p) - reach <= s.dashed(c - 1); });
    if (pass) {
      best = pass;
      best->receiver = u;
    }
  }
  return best;
}

// The point of their goal line (and by how many metres) that their goalkeeper (base teams' wear 1; where it
// was seen lately, else in the middle of the goal) is furthest from reaching in time: the ball is taken to
// leave at kShotSpeed, and the keeper to run at it from rest, catching within kCatchReach.
Shot shot_target(const Situation& s) {
  const Spot keeper = s.opponent(1, kOpponentMemory).value_or(Spot{rcss::kPitchHalfLength - 1, 0});
  Shot best{{rcss::kPitchHalfLength, 0}, -1e9};
  for (int i = -4; i <= 4; ++i) {
    const Spot aim{rcss::kPitchHalfLength, kShotAim * i / 4};
    const double len = std::max(distance(s.ball, aim), 0.1);
    const double ux = (aim.x - s.ball.x) / len, uy = (aim.y - s.ball.y) / len;
    const double along = std::clamp((keeper.x - s.ball.x) * ux + (keeper.y - s.ball.y) * uy, 0.0, len);
    const double aside = distance(keeper, {s.ball.x + along * ux, s.ball.y + along * uy});
    int cycles = 0;  // until the ball passes the keeper's nearest point of its way
    for (double rolled = 0, speed = kShotSpeed; rolled < along && cycles < 50; ++cycles) {
      rolled += speed;
      speed *= s.decay;
    }
    const double margin = aside - kCatchReach - s.dashed(cycles);
    if (margin > best.margin) best = {aim, margin};
  }
  return best;
}

// Whether to shoot: near their goal always, from further out when the keeper cannot get there
// (it starts a cycle late, having to see the kick first).
bool shot_on(const Situation& s) {
  const double d = distance(s.ball, {rcss::kPitchHalfLength, 0});
  return d < kShotRange || (d < kLongShot && shot_target(s).margin > -kKeeperLag);
}

}  // namespace team
