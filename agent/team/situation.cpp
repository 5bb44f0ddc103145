#include "team/situation.hpp"

#include <algorithm>
#include <cstddef>

namespace team {
namespace {
constexpr double kMargin = 1.0;      // metres: nearer than a teammate by less still chases
constexpr double kRolling = 0.5;     // metres a cycle: a loose ball this fast goes to who meets it first
constexpr double kReach = 1;         // metres: about a kickable distance
constexpr double kMateAtBall = 1.5;  // metres: a teammate this near the ball is taking the set play
constexpr int kTakerMemory = 5;      // cycles: a teammate seen at the ball this lately is there still
constexpr double kCloser = 0.1;      // metres: a player nearer the ball by this is surely nearer
constexpr double kPassReach = 1.5;   // metres: an opponent this near a pass's way takes it
constexpr double kUnseenPace = 0.5;  // metres a cycle an opponent out of sight is allowed to have gone
constexpr int kPassListen = 20;      // cycles a said pass is still on its way
constexpr double kL = rcss::kPitchHalfLength;
}  // namespace

Spot toward(Spot from, Spot to, double by) {
  const double d = std::max(distance(from, to), 0.1);
  return {from.x + by * (to.x - from.x) / d, from.y + by * (to.y - from.y) / d};
}

// side_dash_rate 0.4, back_dash_rate 0.7
double dash_rate(double dir) {
  constexpr double side = 0.4, back = 0.7;
  const double a = std::abs(dir);
  return a > 90 ? back - (back - side) * (1 - (a - 90) / 90) : side + (1 - side) * (1 - a / 90);
}

double next_speed(double speed, const rcss::PlayerPhysics& p) {
  return std::min(speed * p.decay + 100 * p.dash_power_rate * p.effort_max, p.speed_max);
}

Situation::Situation(const rcss::WorldModel& world, const Formation& formation)
    : w(world), f(formation), s(world.side() == rcss::Side::Right ? -1 : 1), unum(world.unum()) {
  const rcss::Estimate& e = w.pose();
  me = {s * e.x, s * e.y};
  body = e.body;
  const auto b = w.ball_now();
  ball_known = e.valid && b && w.ball_age() <= kBallForget;
  ball = b ? Spot{s * b->x, s * b->y} : Spot{};
  decay = w.ball_decay();
  // as it rolls now: the sighting's velocity has decayed every cycle since
  const double slowed = std::pow(decay, std::max(w.ball_age(), 0));
  ball_v = {s * w.ball().vx * slowed, s * w.ball().vy * slowed};
  const skills::Senses senses = w.senses();
  kickable = senses.ball_kickable;
  ball_distance = distance(me, ball);
  ball_direction = direction_to(ball);
  if (senses.percept.ball_visible) {  // this cycle's view beats the estimate
    ball_distance = senses.percept.ball_distance;
    ball_direction = senses.percept.ball_direction;
  }
  double speed = 0;
  for (std::size_t k = 1; k < run_.size(); ++k)
    run_[k] = run_[k - 1] + (speed = next_speed(speed, w.default_type()));
  opponent_speed_ = w.fastest_type().top_speed();
  opponent_reach_ = w.widest_kick_reach();
  ball_rank = rank(false);
  goal_side_rank = rank(true);
  our_reach = reach_cycles(me);
  for (int u = 1; u <= kTeamSize; ++u)
    if (u != unum && u != f.goalkeeper && !frozen(w.mate(u)))
      our_reach = std::min(our_reach, reach_cycles(believed(u)));
  double nearest = 1e9;
  for (int u = 1; u <= kTeamSize; ++u)
    if (const std::optional<Spot> seen = mate(u, kMateMemory);
        seen && u != unum && distance(*seen, ball) < nearest) {
      nearest = distance(*seen, ball);
      nearest_mate = u;
    }
  const rcss::HeardPass& pass = w.heard_pass();
  if (pass.step >= 0 && pass.receiver == unum && w.step() - pass.step <= kPassListen &&
      w.play_mode().mode == rcss::PlayMode::PlayOn)
    pass_to_me = ours({pass.x, pass.y});
  offside_line = line_of_seen();
  their_reach = kHorizon + 1;
  for (int o = 1; o <= kTeamSize; ++o)
    if (const std::optional<Spot> seen = opponent(o, kOpponentMemory); seen && !frozen(w.opponent(o)))
      their_reach = std::min(their_reach, reach_cycles(*seen));
}

double Situation::dashed(int cycles) const {
  const int k = std::max(cycles, 0), n = static_cast<int>(run_.size());
  if (k < n) return run_[static_cast<std::size_t>(k)];
  return run_[run_.size() - 1] + (k - n + 1) * (run_[run_.size() - 1] - run_[run_.size() - 2]);
}

Situation::Interception Situation::intercept(double reach) const {
  Interception best{ball, false};
  double least = 1e9;  // metres short of best.at
  double roll = 0, step = 1, speed = 0;
  std::array<double, kHorizon + 1> run{};  // metres covered in k full-power dashes from rest
  for (int k = 0; k <= kHorizon; ++k) {
    if (k > 0)
      run[static_cast<std::size_t>(k)] =
          run[static_cast<std::size_t>(k - 1)] + (speed = next_speed(speed, w.physics()));
    const Spot p{ball.x + ball_v.x * roll, ball.y + ball_v.y * roll};
    if (std::abs(p.x) > rcss::kPitchHalfLength || std::abs(p.y) > rcss::kPitchHalfWidth) break;
    const double need = distance(me, p) - reach, dir = direction_to(p);
    const int turns = turn_cycles(dir);
    const double at_once = need - dash_rate(dir) * run[static_cast<std::size_t>(k)];
    // within kRunAngle `run` dashes at the angle without turning: that is the at-once case
    const double turning = turns > 0 && k >= turns ? need - run[static_cast<std::size_t>(k - turns)] : 1e9;
    if (at_once <= 0 || turning <= 0) return {p, at_once <= 0, k};
    if (std::min(at_once, turning) < least) {
      least = std::min(at_once, turning);
      best = {p, at_once <= turning};
    }
    roll += step;
    step *= decay;
  }
  return best;
}

// The server divides a turn by 1 + inertia_moment * speed, and the speed decays while it
// turns, so a player on the move needs two turns to face about.
int Situation::turn_cycles(double dir) const {
  double left = std::abs(dir), speed = w.speed();
  int n = 0;
  for (; left > kRunAngle && n < 4; ++n) {
    left -= 180 / (1 + w.physics().inertia_moment * speed);
    speed *= w.physics().decay;
  }
  return n;
}

std::optional<Spot> Situation::lately(const rcss::Mate& seen, int memory) const {
  if (seen.seen_step < 0 || w.step() - seen.seen_step > memory) return std::nullopt;
  return ours(seen.at);
}

Spot Situation::believed(int u) const {
  if (const std::optional<Spot> seen = mate(u, kMateMemory)) return *seen;
  return f.spot(u, ball);
}

// A loose ball on the move (a pass, a clearance) is anyone's who gets to its way sooner: the
// player it rolls toward meets it rather than wait until it is the nearest.
int Situation::rank(bool goal_side) const {
  const bool rolling =
      !goal_side && std::hypot(ball_v.x, ball_v.y) > kRolling && !opponent_near(ball, kHeld) && !kickable;
  const int mine = rolling ? reach_cycles(me) : 0;
  int nearer = 0;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == unum || u == f.goalkeeper || frozen(w.mate(u))) continue;
    const Spot at = believed(u);
    if (goal_side && at.x > ball.x - 1) continue;
    if (rolling ? reach_cycles(at) + 1 < mine : distance(at, ball) + kMargin < ball_distance) ++nearer;
  }
  return nearer;
}

double Situation::line_of_seen() {
  std::array<double, 2> last{-kL, -kL};  // the two furthest toward their goal
  int seen = 0;
  for (int o = 1; o <= kTeamSize; ++o)
    if (const std::optional<Spot> at = opponent(o, kOpponentMemory)) {
      ++seen;
      if (at->x > last[0]) {
        last[1] = last[0];
        last[0] = at->x;
      } else if (at->x > last[1]) {
        last[1] = at->x;
      }
    }
  double line = 0;
  const rcss::HeardLine& heard = w.heard_offside_line();
  if (seen >= 2) {
    line = last[1];
    seen_line = line_known = true;
  } else if (heard.step >= 0 && w.step() - heard.step <= kOpponentMemory) {
    line = heard.x;
    line_known = true;
  }
  return std::max({line, ball.x, 0.0});
}

int Situation::reach_cycles(Spot from) const {
  double roll = 0, step = 1;
  for (int k = 0; k <= kHorizon; ++k) {
    const Spot p{ball.x + ball_v.x * roll, ball.y + ball_v.y * roll};
    if (std::abs(p.x) > rcss::kPitchHalfLength || std::abs(p.y) > rcss::kPitchHalfWidth) break;
    if (distance(from, p) - kReach <= dashed(k)) return k;
    roll += step;
    step *= decay;
  }
  return kHorizon + 1;
}

bool Situation::mate_seen_nearer() const {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == unum || u == f.goalkeeper || frozen(w.mate(u))) continue;
    const std::optional<Spot> seen = mate(u, kMateMemory);
    if (seen && distance(*seen, ball) + kMargin < ball_distance) return true;
  }
  return false;
}

bool Situation::mate_at_ball() const {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == unum) continue;
    const std::optional<Spot> seen = mate(u, kMateMemory);
    if (seen && distance(*seen, ball) < kMateAtBall) return true;
  }
  return false;
}

// A field teammate with a lower number seen in the last few cycles within kicking reach of the
// ball, or a player nearer it seen just now without a number (within 3 m outside the view
// cone; the opponents keep 9.15 m away).
bool Situation::other_taker_at_ball() const {
  if (lower_mate_at_ball(kMateAtBall, kTakerMemory)) return true;
  if (w.step() - w.close_step() > 1) return false;
  for (const Spot& p : w.close_players())
    if (distance(ours(p), ball) < std::min(kMateAtBall, ball_distance - kCloser)) return true;
  return false;
}

bool Situation::mate_kicks_first() const { return lower_mate_at_ball(w.kickable_area(), 2); }

bool Situation::lower_mate_at_ball(double radius, int memory) const {
  for (int u = 1; u < unum; ++u) {
    if (u == f.goalkeeper) continue;
    const std::optional<Spot> seen = mate(u, memory);
    if (seen && distance(*seen, ball) < radius) return true;
  }
  return false;
}

bool Situation::opponent_near(Spot p, double radius) const {
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = opponent(o, 2);
    if (seen && distance(*seen, p) < radius) return true;
  }
  return false;
}

bool Situation::first_there(Spot at, int cycles) const {
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = opponent(o, 2);
    if (seen && (distance(*seen, at) - kReach) / opponent_speed_ < cycles) return false;
  }
  return true;
}

bool Situation::heading_in() const {
  if (ball_v.x >= -0.1) return false;
  if (ball.x + ball_v.x / (1 - decay) > -rcss::kPitchHalfLength) return false;  // it rolls v / (1 - decay)
  const double y = ball.y + ball_v.y / ball_v.x * (-rcss::kPitchHalfLength - ball.x);
  return std::abs(y) < rcss::kGoalHalfWidth;
}

// A pass looks further back than a dribble: with 10 cycles, helios-base took 44% of our passes
// in play, with 30 39% (docs/results/team-matches.md).
std::vector<Threat> Situation::threats(bool pass) const {
  std::vector<Threat> t;
  const auto add = [&](const rcss::Mate& seen) {
    const int age = w.step() - seen.seen_step;
    if (seen.seen_step < 0 || age > (pass ? kPassMemory : kOpponentMemory)) return;
    std::optional<double> faces;
    if (seen.body_step == seen.seen_step && age <= 2)
      faces = s > 0 ? seen.body : rcss::normalize_deg(seen.body + 180);
    t.push_back({ours(seen.at), kUnseenPace * age, faces});
  };
  for (int o = 1; o <= kTeamSize; ++o) add(w.opponent(o));
  for (const rcss::Mate& seen : w.unnamed_opponents()) add(seen);
  if (w.step() - w.close_step() <= 1)
    for (const Spot& c : w.close_players()) t.push_back({ours(c), 0, std::nullopt});
  return t;
}

double Situation::taking_reach(int cycles, bool pass) const {
  return (pass ? kPassReach : w.tackle().dist) + opponent_speed_ * (pass ? dashed(cycles - 1) : cycles);
}

bool Situation::beaten_to(const std::vector<Threat>& threats, Spot at, int cycles, bool pass) const {
  const double reach = taking_reach(cycles, pass);
  for (const Threat& t : threats) {
    const double dx = t.at.x - at.x, dy = t.at.y - at.y, r = reach + t.slack;
    if (dx * dx + dy * dy <= r * r) return true;
  }
  return false;
}

double Situation::pass_margin(const std::vector<Threat>& threats, Spot at, int cycles) const {
  const double reach = taking_reach(cycles, true);
  double least = 1e9;
  for (const Threat& t : threats) least = std::min(least, distance(t.at, at) - t.slack - reach);
  return least;
}

// The places a cycle's run can take it are sampled on a fan of ways about the ball's at two
// lengths, those whose straight way crosses this player's body left out: players collide.
bool Situation::could_play_next(const Threat& t, Spot p, Spot shield, double chance) const {
  const double run = opponent_speed_ + t.slack, body_gap = 2 * w.default_type().size;
  const double reach = opponent_reach_, d = distance(t.at, p);
  if (d > run + std::max(reach, w.tackle().dist)) return false;  // too far to matter
  const auto blocked = [&](Spot to) {
    const double dx = to.x - t.at.x, dy = to.y - t.at.y, len2 = dx * dx + dy * dy;
    const double k = std::clamp(((shield.x - t.at.x) * dx + (shield.y - t.at.y) * dy) / len2, 0.0, 1.0);
    return distance({t.at.x + k * dx, t.at.y + k * dy}, shield) < body_gap;
  };
  const auto tackles = [&](Spot from, double facing) {
    const double a = facing * kDeg, dx = p.x - from.x, dy = p.y - from.y;
    return w.tackle().chance(dx * std::cos(a) + dy * std::sin(a), -dx * std::sin(a) + dy * std::cos(a)) >
           chance;
  };
  const auto way_to = [](Spot from, double deg, double len) {
    return Spot{from.x + len * std::cos(deg * kDeg), from.y + len * std::sin(deg * kDeg)};
  };
  const double to_p = std::atan2(p.y - t.at.y, p.x - t.at.x) / kDeg;
  if (d <= reach || tackles(t.at, to_p)) return true;  // it stays, or turns to it
  const double facing = t.body.value_or(to_p);
  for (const double len : {run / 2, run}) {
    // a run straight ahead, then a tackle the way it faces
    if (const Spot to = way_to(t.at, facing, len);
        !blocked(to) && (distance(to, p) <= reach || tackles(to, facing)))
      return true;
    // a run toward the ball, or around this player's body, then a kick (aside slower, if its
    // facing is known)
    for (const double off : {0, -20, 20, -40, 40, -60, 60, -90, 90}) {
      const double way = to_p + off, rate = t.body ? dash_rate(rcss::normalize_deg(way - facing)) : 1;
      if (const Spot to = way_to(t.at, way, len * rate); !blocked(to) && distance(to, p) <= reach)
        return true;
    }
  }
  return false;
}

}  // namespace team
