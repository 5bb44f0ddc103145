#include "team/planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <optional>

#include <spdlog/spdlog.h>

#include "skills/shot.hpp"

namespace team {
namespace {

using rcss::PlayMode;
constexpr double kL = rcss::kPitchHalfLength;

constexpr double kShotRange = 25;    // metres from their goal: shoot (docs/results/team-matches.md)
constexpr double kLongShot = 30;     // metres from their goal: shoot if the keeper cannot get there
constexpr double kKeeperLag = 1;     // metres: a keeper sees a shot a cycle after the kick
constexpr double kShotAim = 5.6;     // metres from the middle of the goal: the widest aim (a post is at 7.01)
constexpr double kShotSpeed = 2.5;   // metres a cycle: a full-power kick's usual first speed
constexpr double kCatchReach = 1.3;  // metres: a keeper's catch (catchable_area_l 1.2, and the ball)
constexpr double kArrival = 0.8;     // metres a cycle: a set play's pass as it reaches the receiver
constexpr double kShortPass = 20;    // metres: the longest pass of a field player's restart in our half
constexpr double kBackPass = 5;      // metres a pass may lose (none in our third)
constexpr int kDribbleCycles = 6;    // cycles of roll: a dribble meets its ball within these
constexpr double kDribbleWide = 90;  // degrees off upfield: the widest way a dribble goes
constexpr double kDribbleBack = 1;   // metres: a dribble may lose this much ground
constexpr std::array<double, 2> kLeads = {5, 10};  // metres beyond the receiver a through pass goes
constexpr double kThroughSlack = 3;                // metres from there it must be met
constexpr double kHoldTackle = 0.1;                // a tackle's chance above which a held ball is not safe
constexpr double kHoldWay = 15;                    // degrees between the spots around the body a hold tries
constexpr double kHoldNear = 0.6;  // metres from the body: clear of it (player_size + ball_size 0.385)
constexpr double kHoldFar = 10;    // metres: opponents further than this from a held ball count alike
constexpr double kClearWide = 80;  // degrees off upfield: the widest way a clearance goes
constexpr double kClearWay = 10;   // degrees between the ways a clearance tries
// The evaluator's weights, in units of the ball's place (place_value).
constexpr double kShotWorth = 2;          // a shot that is on beats any pass
constexpr double kPassRisk = 0.05;        // a pass, even one checked, can go astray
constexpr double kRollRisk = 0.002;       // a cycle more of roll gives the unseen more time
constexpr double kKeep = 0.03;            // a dribble keeps the ball with the player who has it
constexpr double kClearLoss = 0.3;        // a clearance mostly goes to the opponent
constexpr double kHoldRisk = 0.1;         // a held ball gains nothing and lets them close in: any
                                          // safe pass losing less than kBackPass beats it
constexpr double kShortPerMetre = 0.005;  // a short restart: the nearer teammate the better

// What the ball at `p` is worth to us: the ground gained, and the nearness to their goal.
double place_value(Spot p) {
  const double gained = (p.x + kL) / (2 * kL);
  const double near_goal = std::max(0.0, 1 - distance(p, {kL, 0}) / 35);
  return gained + 0.5 * near_goal;
}

bool restart(const Situation& s) {
  const PlayMode mode = s.w.play_mode().mode;
  return mode != PlayMode::PlayOn && mode != PlayMode::KickOff && mode != PlayMode::GoalKick;
}

// A field player's restart in our half goes short, to the nearest teammate that meets it:
// helios-base, kept 9.15 m off, reached a long one first (docs/results/team-matches.md).
bool short_restart(const Situation& s) { return restart(s) && s.unum != s.f.goalkeeper && s.ball.x < 0; }

// For each way (degrees off upfield, ours) and speed, the first cycle of roll, within `cycles`,
// at which `meets` says the ball is met; a candidate where none of `them` gets to the ball on
// its way first, nor to the meeting a cycle later. The ball is met outside our area, and a
// ball that starts outside never rolls through it.
void rolls(const Situation& s, const std::vector<Threat>& them, BallMove move,
           const std::vector<double>& ways, std::initializer_list<double> speeds, int cycles, double least,
           const std::function<bool(Spot, int)>& meets, std::vector<BallMove>& out) {
  const bool pass = move.kind != Move::Dribble;
  for (const double way : ways) {
    const double ux = std::cos(way * kDeg), uy = std::sin(way * kDeg);
    const double dir = s.bearing(s.ball, {s.ball.x + 10 * ux, s.ball.y + 10 * uy});
    for (const double asked : speeds) {
      // rolled at the speed the kick gives: a ball asked for more leaves as fast as one kick can
      const double speed = plan_kick(s, dir, asked).speed;
      if (speed <= 0) continue;
      double roll = 0, step = speed;
      for (int c = 1; c <= cycles; ++c) {
        roll += step;
        step *= s.decay;
        const Spot p{s.ball.x + roll * ux, s.ball.y + roll * uy};
        if (std::abs(p.x) > kL - 1 || std::abs(p.y) > rcss::kPitchHalfWidth - 1 ||
            (in_our_area(p) && !in_our_area(s.ball)) || s.beaten_to(them, p, c, pass))
          break;
        if (in_our_area(p) || !meets(p, c)) continue;
        if (!s.beaten_to(them, p, c + 1, pass) && p.x - s.ball.x > least) {
          move.direction = dir;
          move.speed = speed;
          move.cycles = c;
          move.at = p;
          move.velocity = {speed * ux, speed * uy};
          out.push_back(move);
        }
        break;
      }
    }
  }
}

// Passes to each field teammate 3-35 m away (where it is believed to be): to its feet or
// 5-10 degrees aside, and through passes 5 or 10 m beyond it toward their goal, that it meets,
// turning once and running, before any opponent could get to the ball.
void passes(const Situation& s, std::vector<BallMove>& out) {
  const std::vector<Threat> them = s.threats(true);
  const PlayMode mode = s.w.play_mode().mode;
  const bool short_only = short_restart(s);
  const double longest = short_only ? kShortPass : kPassMax;
  const double least = mode == PlayMode::KickOff ? -2 * kL : s.ball.x < kPressLine ? 0 : -kBackPass;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == s.unum || u == s.f.goalkeeper) continue;
    // in play a pass goes to a teammate seen lately, not to its formation spot: 40% of our
    // passes went to teammates unseen for 20 cycles, and the other side took more of them
    // (docs/results/passes.md); a set play's receivers stand where the taker waited
    const std::optional<Spot> seen = s.mate(u, kMateMemory);
    if (!seen && mode == PlayMode::PlayOn) continue;
    const Spot at = seen ? *seen : s.believed(u);
    const double d = distance(at, s.ball);
    if (d < kPassMin || d > longest) continue;
    // a goal kick must leave the area before anyone plays it: one rolling to a teammate in the
    // area let the referee drop the ball (docs/results/team-matches.md)
    if (mode == PlayMode::GoalKick && in_our_area(at)) continue;
    const auto meets = [&](Spot p, int c) { return meets_in_time(s, at, p, c); };
    const double to = std::atan2(at.y - s.ball.y, at.x - s.ball.x) / kDeg;
    // a set play's pass may also be sent to arrive slowly, at kArrival
    const double slow = kArrival + (1 - s.decay) * d;
    BallMove move;
    move.kind = Move::Pass;
    move.receiver = u;
    if (short_only)
      rolls(s, them, move, {to - 5, to, to + 5}, {slow}, Situation::kHorizon, least, meets, out);
    else if (restart(s))
      rolls(s, them, move, {to - 5, to, to + 5}, {slow, 1.6, 2.4}, Situation::kHorizon, least, meets, out);
    else
      rolls(s, them, move, {to - 10, to - 5, to, to + 5, to + 10}, {1.2, 1.6, 2.0, 2.4, 2.8},
            Situation::kHorizon, least, meets, out);
    if (short_only) continue;
    move.kind = Move::ThroughPass;
    for (const double lead : kLeads) {  // met there: a ball that rolls on far beyond is anyone's
      const Spot beyond{std::min(at.x + lead, kL - 2), at.y};
      const double way = std::atan2(beyond.y - s.ball.y, beyond.x - s.ball.x) / kDeg;
      rolls(
          s, them, move, {way}, {1.6, 2.0, 2.4, 2.8}, Situation::kHorizon, least,
          [&](Spot p, int c) { return distance(p, beyond) <= kThroughSlack && meets(p, c); }, out);
    }
  }
}

// Dribbles: the ball kicked a few metres ahead for this player to meet again, where no opponent
// could get within a tackle of it on its way first. The kick is this cycle, so this player has
// one dash less than the ball has cycles of roll.
void dribbles(const Situation& s, std::vector<BallMove>& out) {
  const double reach = s.w.kickable_area() - kSureKick;
  static const std::vector<double> ways = [] {
    std::vector<double> w;
    for (double way = -kDribbleWide; way <= kDribbleWide; way += 15) w.push_back(way);
    return w;
  }();
  BallMove dribble;
  dribble.kind = Move::Dribble;
  rolls(
      s, s.threats(false), dribble, ways, {0.6, 0.8, 1.0, 1.2}, kDribbleCycles, -kDribbleBack,
      [&](Spot p, int c) {
        const double to = s.direction_to(p);
        const int turns = s.turn_cycles(to);
        const double run = turns > 0 ? s.dashed(c - 1 - turns) : dash_rate(to) * s.dashed(c - 1);
        return c - 1 - turns >= 0 && distance(s.me, p) - reach <= run;
      },
      out);
}

// Holding the ball: with an opponent closing in, one kick moves the ball to the spot within this
// player's reach next cycle that is furthest from every opponent, and so keeps it until a pass
// or dribble opens, as base teams do (helios-base keeps the ball 10-13 kicks a possession). A
// spot counts only where no opponent could kick or tackle it next cycle (this player's body
// shields it; a tackle reaches only ahead of the tackler), the kick must get it there, and the
// ball stays in.
void holds(const Situation& s, std::vector<BallMove>& out) {
  const std::vector<Threat> them = s.threats(false);
  const Spot next = next_place(s);
  const double reach = s.w.kickable_area() - kSureKick;
  std::optional<BallMove> best;
  double most = -1e9;
  for (const double r : {kHoldNear, (kHoldNear + reach - 0.1) / 2, std::max(kHoldNear, reach - 0.1)})
    for (double a = -180; a < 180; a += kHoldWay) {
      const Spot p{next.x + r * std::cos(a * kDeg), next.y + r * std::sin(a * kDeg)};
      if (std::abs(p.x) > kL - 0.5 || std::abs(p.y) > rcss::kPitchHalfWidth - 0.5) continue;
      double nearest = kHoldFar;
      for (const Threat& t : them) nearest = std::min(nearest, distance(t.at, p) - t.slack);
      // upfield of the body on a tie: where the next dribble or pass goes
      const double room = nearest + 0.01 * std::cos(a * kDeg);
      if (room <= most) continue;  // checked only if it would be the best
      if (std::any_of(them.begin(), them.end(),
                      [&](const Threat& t) { return s.could_play_next(t, p, next, kHoldTackle); }))
        continue;
      const double dir = s.bearing(s.ball, p), speed = distance(s.ball, p);
      if (!plan_kick(s, dir, speed).exact) continue;
      most = room;
      BallMove hold;
      hold.kind = Move::Hold;
      hold.direction = dir;
      hold.speed = speed;
      hold.cycles = 1;
      hold.at = p;
      hold.velocity = {p.x - s.ball.x, p.y - s.ball.y};
      best = hold;
    }
  if (best) out.push_back(*best);
}

// Clearances: the ball kicked as hard as one kick can along a fan of ways upfield, each met
// where the first player could get to it, a teammate seen lately or an opponent (or where it
// leaves the pitch, theirs then). An unchecked clearance toward the wing was met by them a
// median 15 m from where it was kicked (docs/results/pressure.md).
void clearances(const Situation& s, std::vector<BallMove>& out) {
  const std::vector<Threat> them = s.threats(true);
  for (double way = -kClearWide; way <= kClearWide; way += kClearWay) {
    const double ux = std::cos(way * kDeg), uy = std::sin(way * kDeg);
    BallMove clear;
    clear.kind = Move::Clear;
    clear.direction = s.bearing(s.ball, {s.ball.x + 10 * ux, s.ball.y + 10 * uy});
    clear.speed = plan_kick(s, clear.direction, s.w.ball_speed_max()).speed;
    if (clear.speed <= 0) continue;
    clear.velocity = {clear.speed * ux, clear.speed * uy};
    double roll = 0, step = clear.speed;
    for (int c = 1; c <= Situation::kHorizon && clear.receiver == 0; ++c) {
      roll += step;
      step *= s.decay;
      const Spot p{s.ball.x + roll * ux, s.ball.y + roll * uy};
      if (std::abs(p.x) > kL || std::abs(p.y) > rcss::kPitchHalfWidth) break;
      clear.at = p;
      clear.cycles = c;
      if (s.beaten_to(them, p, c, true)) break;
      for (int u = 1; u <= kTeamSize && clear.receiver == 0; ++u)
        if (const std::optional<Spot> mate = s.mate(u, kMateMemory);
            mate && u != s.unum && u != s.f.goalkeeper && meets_in_time(s, *mate, p, c))
          clear.receiver = u;
    }
    if (clear.cycles > 0) out.push_back(clear);
  }
}

}  // namespace

// The ball's place where a move leaves it ours, less what each kind of move risks; a shot that
// is on beats them all.
double evaluate(const Situation& s, const BallMove& move) {
  switch (move.kind) {
    case Move::Shot: return kShotWorth + 0.1 * shot_target(s).margin;
    case Move::Pass:
      if (short_restart(s)) return place_value(s.ball) - kShortPerMetre * distance(move.at, s.ball);
      return place_value(move.at) - kPassRisk - kRollRisk * move.cycles;
    case Move::ThroughPass: return place_value(move.at) - kPassRisk - kRollRisk * move.cycles;
    case Move::Dribble: return place_value(move.at) + kKeep - kRollRisk * move.cycles;
    case Move::Hold: return place_value(s.ball) - kHoldRisk;
    case Move::Clear:  // a teammate's first: as good as a pass (not at a restart kept short); else
                       // mostly theirs where it is met
      if (move.receiver != 0 && !short_restart(s))
        return place_value(move.at) - kPassRisk - kRollRisk * move.cycles;
      return (1 - kClearLoss) * place_value(move.at) - kClearLoss;
  }
  return 0;
}

std::vector<BallMove> candidates(const Situation& s, MoveKinds kinds) {
  std::vector<BallMove> out;
  if (kinds.shots && shot_on(s)) {
    BallMove shot;
    shot.kind = Move::Shot;
    shot.at = shot_target(s).at;
    out.push_back(shot);
  }
  if (kinds.passes) passes(s, out);
  if (kinds.dribbles) dribbles(s, out);
  if (kinds.holds) holds(s, out);
  if (kinds.clears) clearances(s, out);
  for (BallMove& m : out) m.value = evaluate(s, m);
  return out;
}

std::optional<BallMove> plan(const Situation& s, MoveKinds kinds) {
  const std::vector<BallMove> all = candidates(s, kinds);
  const auto best = std::max_element(all.begin(), all.end(),
                                     [](const BallMove& a, const BallMove& b) { return a.value < b.value; });
  if (best == all.end()) return std::nullopt;
  return *best;
}

void play(const Situation& s, Memory& m, const BallMove& move, rcss::Commands& out) {
  static constexpr const char* kNames[] = {"shot", "pass", "through pass", "dribble", "hold", "clearance"};
  spdlog::debug("cycle {}: player {} plays a {} to ({:.1f}, {:.1f}), worth {:.3f}", s.w.time(), s.unum,
                kNames[static_cast<int>(move.kind)], move.at.x, move.at.y, move.value);
  switch (move.kind) {
    case Move::Shot:
    case Move::Clear:
      ++(move.kind == Move::Shot ? m.stats.shots : m.stats.clears);
      kick_well(s, m, move.at, s.w.ball_speed_max(), out);
      return;
    case Move::Pass:
    case Move::ThroughPass:
      ++m.stats.passes;
      m.pass = {s.w.step(), move.receiver, move.at, s.ball, move.velocity};
      break;
    case Move::Dribble:
      ++m.stats.dribbles;
      m.dribble_until = s.w.step() + move.cycles;
      break;
    case Move::Hold: ++m.stats.holds; break;
  }
  ++m.stats.kicks;
  kick_to(s, move.direction, move.speed, out);
}

void take_kick(const Situation& s, Memory& m, rcss::Commands& out) {
  if (const std::optional<BallMove> best = plan(s, {.shots = true, .passes = true, .clears = true}))
    play(s, m, *best, out);
}

// The point of their goal line (and by how many metres) that their goalkeeper (base teams' wear
// 1; where it was seen lately, else in the middle of the goal) is furthest from reaching in
// time: the ball is taken to leave at kShotSpeed, and the keeper to run at it from rest,
// catching within kCatchReach.
Shot shot_target(const Situation& s) {
  const Spot keeper = s.opponent(1, kOpponentMemory).value_or(Spot{kL - 1, 0});
  const skills::Point in_way[] = {{keeper.x, keeper.y}};
  const skills::Aim aim =
      skills::best_aim({s.ball.x, s.ball.y}, kL, kShotAim, 9, in_way, {kShotSpeed, s.decay, kCatchReach},
                       [&s](int cycles) { return s.dashed(cycles); });
  return {{aim.at.x, aim.at.y}, aim.margin};
}

// It starts a cycle late, having to see the kick first.
bool shot_on(const Situation& s) {
  const double d = distance(s.ball, {kL, 0});
  return d < kShotRange || (d < kLongShot && shot_target(s).margin > -kKeeperLag);
}

// It hears of the kick the cycle after it and may have to turn, so it has a cycle less of running
// than the ball rolls, and one more in hand (of our passes helios-base took, it took half after
// the ball had reached the receive point: docs/results/passes.md).
bool meets_in_time(const Situation& s, Spot at, Spot p, int cycles) {
  return distance(at, p) - (s.w.kickable_area() - kSureKick) <= s.dashed(cycles - 2);
}

}  // namespace team
