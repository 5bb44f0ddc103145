#include "team/tactics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "rcss/say.hpp"

namespace team {
namespace {

using rcss::PlayMode;
using rcss::Spot;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kBallForget = 30;          // cycles after which an unseen ball's place is not trusted
constexpr int kMateMemory = 20;          // cycles a teammate is believed where it was seen
constexpr double kMargin = 1.0;          // metres: nearer than a teammate by less still chases
constexpr double kRolling = 0.5;         // metres a cycle: a loose ball this fast goes to who meets it first
constexpr double kKeepAway = 10;         // metres from the ball on their set plays (the rules say 9.15)
constexpr double kKeeperRush = 4;        // metres: a held ball this near is still the keeper's
constexpr double kHeld = 2;              // metres: an opponent this near the ball holds it
constexpr double kPressed = 5;           // metres: an opponent this near the ball presses its holder
constexpr double kMaxCatchAngle = 90;    // degrees: rcssserver 19 clamps catches to +-90 of the body
constexpr double kGoalHalfWidth = 7.01;  // rcssserver's goal_width / 2
constexpr int kRestartWait = 80;         // cycles our set plays wait (the referee drops the ball at 100)
constexpr double kKeeperWait = 0.5;      // metres: a keeper this near where it catches the ball waits
constexpr double kCatchAside = 0.45;     // metres: half catchable_area_w, less the see's noise
constexpr double kSureKick = 0.2;        // metres inside the kickable distance, for the see's noise
constexpr int kSetPlayPatience = 25;     // cycles of our set play before anyone near takes it
constexpr double kLateTakerRange = 30;   // metres
constexpr int kFaultGuard = 10;          // cycles a set play's taker leaves the ball alone after its kick
constexpr double kMateAtBall = 1.5;      // metres: a teammate this near the ball is taking the set play
constexpr int kTakerMemory = 5;          // cycles: a teammate seen at the ball this lately is there still
constexpr double kCloser = 0.1;          // metres: a player nearer the ball by this is surely nearer
constexpr double kRunAngle = 35;         // degrees: a target this far aside is run to without turning
constexpr double kTackleDist = 2, kTackleWidth = 1.25;  // rcssserver 19's tackle_dist, tackle_width
constexpr double kTackleFails = 0.3;                    // tackle only when it fails this rarely
constexpr double kKeeperTackleFails = 0.5;              // a shot that would pass the keeper is worth more
constexpr double kTacklePush = 2.7;  // metres a cycle: tackle_power_rate * max_tackle_power
constexpr double kTackleGain = 0.8;  // metres a cycle upfield: a weaker push leaves them the ball
constexpr double kSideStep = 5;      // metres: nearer spots are reached facing the ball
constexpr double kPressLine = -25;   // metres: a ball behind is cleared
constexpr double kCover = 1.5;       // metres goal-side of the ball for the one closing it down
constexpr double kMaxLead = 5;       // cycles of the ball's roll to run ahead of
constexpr double kOnSpot = 0.8;      // metres: a cover this near its spot is on it
// metres from their goal: shoot. helios-base scored from 41% of its shots from 16-25 m against us
// (57% within 16 m, none beyond) over 8 full matches; our team against itself, shooting only
// within 16 m (or where the keeper cannot get), scored in none of 34 matches; shooting within
// 25 m, the two teams shot 0.5-0.6 times a match from 16-25 m and scored once in 24
constexpr double kShotRange = 25;
constexpr double kLongShot = 30;         // metres from their goal: shoot if the keeper cannot get there
constexpr double kKeeperLag = 1;         // metres: a keeper sees a shot a cycle after the kick
constexpr double kBallDecay = 0.94;      // rcssserver's ball_decay
constexpr double kOpponentSpeed = 1.05;  // metres a cycle: a fast player type's top speed
constexpr double kOpponentReach = 1;     // metres: about a kickable distance
constexpr int kOpponentMemory = 10;      // cycles an opponent is believed where it was seen
constexpr int kPassMemory = 30;          // the same for a pass, which goes further (see threats)
constexpr double kMarkZone = 25;         // metres from a player's spot: opponents it may mark
constexpr double kForwardLine = -15;     // metres: spots upfield of this line are the forwards'
constexpr double kForwardLead = 10;      // metres ahead of a ball in their half that forwards go
constexpr double kMarkGap = 1.5;         // metres goal-side of the opponent marked
constexpr double kMarkAhead = 5;         // metres: opponents further upfield of the ball are not marked
constexpr double kOpen = 4;              // metres: an opponent this near a pass's way closes it
constexpr double kPost = 6.5;            // metres from the middle of the goal: just inside a post
constexpr double kShotAim = 5.6;     // metres from the middle of the goal: the widest aim (a post is at 7.01)
constexpr double kShotSpeed = 2.5;   // metres a cycle: a full-power kick's usual first speed
constexpr double kCatchReach = 1.3;  // metres: a keeper's catch (catchable_area_l 1.2, and the ball)
constexpr double kStaminaReserve = 3000;  // above effort_dec_thr * stamina_max (2400)
constexpr double kRecoveryDash = 40;      // about stamina_inc_max (45): a dash that costs no more
constexpr double kNearBall = 15;          // metres
constexpr double kMaxNeck = 90;           // rcssserver's maxneckang (and -minneckang)
constexpr double kCloseView = 8;          // metres from the ball: a narrow view nearer
constexpr double kWideView = 25;          // metres from the ball: a wider view beyond
constexpr double kArrival = 0.8;          // metres a cycle: a pass's speed as it reaches the receiver
constexpr double kLayRoom = 3.5;          // metres: with no opponent this near the ball, a kick may take two
constexpr double kKickShort = 0.4;        // metres a cycle: two kicks must gain this over one
constexpr double kShortPass = 20;         // metres: the longest pass of a free kick in our half
constexpr double kShortBack = 5;          // metres toward our goal line a short pass may go
constexpr int kDribbleCycles = 6;         // cycles of roll: a dribble meets its ball within these
constexpr double kDribbleWide = 90;       // degrees off upfield: the widest way a dribble goes
constexpr double kDribbleBack = 1;        // metres: a dribble may lose this much ground
constexpr double kPassReach = 1.5;        // metres: an opponent this near a pass's way takes it
constexpr double kPassMin = 3, kPassMax = 35;  // metres from the ball to a teammate passed to
constexpr double kAreaX = -rcss::kPitchHalfLength + 16.5, kAreaY = 20.16;        // our penalty area
constexpr double kGoalAreaX = -rcss::kPitchHalfLength + 5.5, kGoalAreaY = 9.16;  // our goal area

double distance(Spot a, Spot b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool in_our_area(Spot p) { return p.x < kAreaX && std::abs(p.y) < kAreaY; }

// The point `by` metres from `from` toward `to`.
Spot toward(Spot from, Spot to, double by) {
  const double d = std::max(distance(from, to), 0.1);
  return {from.x + by * (to.x - from.x) / d, from.y + by * (to.y - from.y) / d};
}

// rcssserver 19's dash rate for a dash `dir` degrees off the body (side_dash_rate 0.4,
// back_dash_rate 0.7).
double dash_rate(double dir) {
  constexpr double side = 0.4, back = 0.7;
  const double a = std::abs(dir);
  return a > 90 ? back - (back - side) * (1 - (a - 90) / 90) : side + (1 - side) * (1 - a / 90);
}

// The speed after one more full-power dash for a player of type `p` (a dash at rate r goes r
// times as far).
double next_speed(double speed, const rcss::PlayerPhysics& p) {
  return std::min(speed * p.decay + 100 * p.dash_power_rate * p.effort_max, p.speed_max);
}

// Metres covered in `cycles` full-power dashes from rest, by a player of the default type (by
// then at its top speed: beyond the table, a dash a cycle at it).
double dashed(int cycles) {
  constexpr int kTable = 64;
  static const std::array<double, kTable> run = [] {
    std::array<double, kTable> r{};
    double speed = 0;
    for (std::size_t k = 1; k < r.size(); ++k)
      r[k] = r[k - 1] + (speed = next_speed(speed, rcss::PlayerPhysics{}));
    return r;
  }();
  const int k = std::max(cycles, 0);
  if (k < kTable) return run[static_cast<std::size_t>(k)];
  return run[kTable - 1] + (k - kTable + 1) * (run[kTable - 1] - run[kTable - 2]);
}

// The fastest a kick of at most `max_accel` sends off along (ux, uy) a ball rolling at (bx, by),
// capped at `cap`; none if the kick cannot even cancel the roll across that way.
std::optional<double> fastest_departure(double max_accel, double bx, double by, double ux, double uy,
                                        double cap) {
  const double along = ux * bx + uy * by, across2 = bx * bx + by * by - along * along;
  const double room = max_accel * max_accel - across2;
  if (room < 0) return std::nullopt;
  return std::clamp(along + std::sqrt(room), 0.0, cap);  // 0: it can only be stopped
}

}  // namespace

// This cycle's facts, all in our coordinates (our goal at x = -52.5).
struct Tactics::View {
  const rcss::WorldModel& w;
  double s;  // +1 on the left, -1 on the right: ours = s * global
  int unum;
  Spot me;
  double body;  // global body direction
  bool ball_known;
  Spot ball, ball_v;                     // the ball's velocity as estimated from its last sightings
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
    ball_v = {s * w.ball().vx, s * w.ball().vy};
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
  double direction_to(Spot p) const { return bearing(me, p); }
  // The direction from `from` to `to` (ours) relative to the body, degrees.
  double bearing(Spot from, Spot to) const {
    return rcss::normalize_deg(std::atan2(s * (to.y - from.y), s * (to.x - from.x)) / kDeg - body);
  }
  bool our(rcss::Side side) const { return side == w.side(); }
  // The first place on the rolling ball's way that this player can reach in time to come
  // within `reach` of it, and whether it gets there sooner dashing that way at once (at the
  // server's reduced rate for the angle) than turning first. A ball it cannot reach before it
  // leaves the pitch (a shot into our goal) or comes to rest: the place on its way inside the
  // pitch that it falls least short of, the same way (`cycles` stays kHorizon).
  static constexpr int kHorizon = 40;
  struct Interception {
    Spot at;
    bool without_turning = false;
    int cycles = kHorizon;  // until this player is there
  };
  Interception intercept(double reach) const {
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
      step *= kBallDecay;
    }
    return best;
  }
  // Cycles of turning before the body faces `dir` (degrees off it) to within kRunAngle: the
  // server divides a turn by 1 + inertia_moment * speed, and the speed decays while it turns,
  // so a player on the move needs two turns to face about.
  int turn_cycles(double dir) const {
    double left = std::abs(dir), speed = w.speed();
    int n = 0;
    for (; left > kRunAngle && n < 4; ++n) {
      left -= 180 / (1 + w.physics().inertia_moment * speed);
      speed *= w.physics().decay;
    }
    return n;
  }
  // Opponent `o`, or teammate `u`, where it was seen in the last `memory` cycles, if it was.
  std::optional<Spot> opponent(int o, int memory) const { return lately(w.opponent(o), memory); }
  std::optional<Spot> mate(int u, int memory) const { return lately(w.mate(u), memory); }
  std::optional<Spot> lately(const rcss::Mate& seen, int memory) const {
    if (seen.seen_step < 0 || w.step() - seen.seen_step > memory) return std::nullopt;
    return Spot{s * seen.at.x, s * seen.at.y};
  }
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
    case Role::Cover: ++stats_.cover; break;
    case Role::Mark: ++stats_.mark; break;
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
  out.limit_dash(dash_limit(v));
  if (catch_ban_ > 0) --catch_ban_;
  if (w.play_mode().text != mode_) {
    mode_.assign(w.play_mode().text);
    mode_start_ = w.time();
  }
  const PlayMode m = w.play_mode().mode;
  if (m == PlayMode::BeforeKickOff || m == PlayMode::Goal) {  // placed already: face the centre
    count(Role::Setup);
    face_centre(v, out);
    return true;
  }
  if (!v.ball_known) {
    count(Role::Search);
    out.turn(60);
    return true;
  }
  if (m != PlayMode::PlayOn) return set_play(v, out);
  if (v.unum == f_->goalkeeper) return keeper(v, out);
  // the taker of a set play may not play the ball again before another player has (the referee
  // gives the opponents a free kick): a kick-off passed back rolls past its taker
  const bool barred = v.w.step() - set_kick_step_ <= kFaultGuard;
  if (!barred && tackle(v, out, kTackleFails)) return true;
  if (!barred && rank(v, false) == 0) {
    count(Role::Chaser);
    // near our goal a ball at the feet is cleared, near theirs it is shot
    // a pressed player passes when a pass is on (the rule set would dribble into them)
    if (v.kickable) {
      const bool pressed = opponent_near(v, v.ball, kPressed);
      if (v.ball.x < kPressLine || shot(v)) {
        take_kick(v, out);
        return true;
      }
      if (pressed)
        if (const std::optional<Roll> pass = pass_way(v)) {
          play_pass(*pass, v, out);
          return true;
        }
      // in our half, or pressed, the ball is dribbled where no opponent gets to it first
      if (pressed || v.ball.x < 0) {
        if (const std::optional<Roll> d = dribble_way(v)) {
          ++stats_.kicks;
          ++stats_.dribbles;
          dribble_until_ = v.w.step() + d->cycles;
          kick_to(v, d->direction, d->speed, out);
          return true;
        }
      }
    } else if (v.w.step() <= dribble_until_) {  // after its dribbled ball
      go_to_ball(v, out, 100);
      return true;
    }
    // an opponent dribbling in our half is met goal side, not chased: running at a dribbled ball
    // ends level with it, where it can be neither kicked nor tackled
    if (!v.kickable && v.ball.x < 0 && opponent_near(v, v.ball, kHeld)) return cover(v, out, 0);
    return false;  // the rule set plays
  }
  // in our half the nearest of those between the ball and our goal closes it down from there
  // (the next of them blocks the way to the post nearer the ball, a little further back)
  if (!barred && v.ball.x < 0 && v.me.x < v.ball.x - 1) {
    const int r = rank(v, true);
    if (r <= 1) return cover(v, out, r);
  }
  // in their half a forward goes ahead of the ball, where a pass can find it near their goal,
  // rather than mark an opponent behind
  const bool ahead = v.ball.x > 0 && f_->home[static_cast<std::size_t>(v.unum)].x > kForwardLine;
  if (!ahead && mark(v, out)) return true;
  count(Role::Support);
  Spot spot = f_->spot(v.unum, v.ball);
  if (ahead) spot.x = std::max(spot.x, std::min(v.ball.x + kForwardLead, rcss::kPitchHalfLength - 12));
  hold(v, spot, out, 1.5);
  return true;
}

// Close the ball down from goal side, and clear it once at the feet: the first (`lane` 0) on
// the ball's way to the middle of our goal, the second on its way to the nearer post.
bool Tactics::cover(const View& v, rcss::Commands& out, int lane) {
  count(Role::Cover);
  if (v.kickable) {
    take_kick(v, out);
    return true;
  }
  const Spot goal{-rcss::kPitchHalfLength, lane == 0 ? 0.0 : (v.ball.y < 0 ? -kPost : kPost)};
  // ahead of the ball by what it rolls while this player runs there (at about a metre a cycle)
  const double lead = std::min(distance(v.me, v.ball), kMaxLead);
  const Spot ahead{v.ball.x + v.ball_v.x * lead, v.ball.y + v.ball_v.y * lead};
  const Spot spot = toward(ahead, goal, std::min(lane == 0 ? kCover : 2 * kCover, distance(ahead, goal) / 2));
  const double d = distance(v.me, spot);
  if (lane == 0 && d < kOnSpot)  // in the ball's way: go at it
    go_to_ball(v, out, 100);
  else if (d < kOnSpot)
    hold(v, spot, out, kOnSpot);
  else if (d < kSideStep)  // near, a dash aside beats a turn that the dribble's next kick undoes
    out.dash_at(v.direction_to(spot), 100);
  else  // at full speed: sidesteps (at 40% of a dash) fall behind a dribbler
    run(v.direction_to(spot), 100, out);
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
bool Tactics::mark(const View& v, rcss::Commands& out) {
  if (v.unum == f_->goalkeeper) return false;
  std::vector<Spot> them;
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = v.opponent(o, kOpponentMemory);
    // one well upfield of the ball can only take it back: the line holds goal side instead
    if (seen && seen->x <= 0 && seen->x < v.ball.x + kMarkAhead && distance(*seen, v.ball) >= 3)
      them.push_back(*seen);
  }
  std::vector<std::pair<int, Spot>> us;  // markers and their spots
  for (int u = 1; u <= kTeamSize; ++u)
    if (u != f_->goalkeeper) us.emplace_back(u, f_->spot(u, v.ball));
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
    if (us[bi].first == v.unum) marked = them[bj];
    us.erase(us.begin() + static_cast<std::ptrdiff_t>(bi));
    them.erase(them.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  if (!marked) return false;
  count(Role::Mark);
  const Spot between{(v.ball.x - rcss::kPitchHalfLength) / 2, v.ball.y / 2};
  hold(v, toward(*marked, between, kMarkGap), out, 0.7);
  return true;
}

// Keep the ball in view: the head turns toward it (where this cycle's turn leaves the body),
// within the neck's range. A player that has lost it looks straight ahead while its body
// turns round to find it (a sweeping head could keep step with the turns and never face it).
void Tactics::look(const rcss::WorldModel& w, rcss::Commands& out) {
  const View v(w);
  if (!w.pose().valid) return;
  const double target = v.ball_known ? v.ball_direction - out.body_turn() : 0;
  const double moment = std::clamp(target, -kMaxNeck, kMaxNeck) - w.pose().neck;
  if (std::abs(moment) > 1) out.turn_neck(moment);
  // Far from the ball a wide view (180 degrees, a see every third cycle in synch see) shows the
  // players to mark and pass to; nearer, the normal one (120 degrees, every second) follows the
  // ball closer; close to it the narrow one (60 degrees, every cycle) sees a dribbled ball every
  // time it moves. Between the distances the view stays as it is.
  const char* want = !v.ball_known                                                         ? "normal"
                     : v.ball_distance < kCloseView + (w.view_width() == "narrow" ? 2 : 0) ? "narrow"
                     : v.ball_distance > kWideView                                         ? "wide"
                     : v.ball_distance < kWideView - 5 || w.view_width() == "narrow"       ? "normal"
                                                                                           : nullptr;
  if (want && w.view_width() != want) out.change_view(want);
  // The teammate nearest the ball tells the others where it is and how it rolls, when it sees
  // it this cycle and does not kick it (a kick changes the roll): librcsc's ball part, which
  // helios-base players understand too.
  if (w.ball_age() == 0 && w.ball().heard_from == 0 && w.ball().global && !out.kick() && rank(v, false) == 0)
    out.say(rcss::say::ball_part({{v.ball.x, v.ball.y}, {v.ball_v.x, v.ball_v.y}}, w.ball_speed_max()));
}

void Tactics::idle(const rcss::WorldModel& w, rcss::Commands& out) {
  const View v(w);
  if (!v.ball_known) {
    out.turn(60);
  } else if (v.kickable) {
    take_kick(v, out);
  } else {
    go_to_ball(v, out, 100);
  }
}

// How many field players are nearer the ball than this player, as far as it knows (0: it is the
// nearest); with `goal_side`, counting only those between the ball and our goal line. A loose
// ball on the move (a pass, a clearance) is anyone's who gets to its way sooner: the player it
// rolls toward meets it rather than wait until it is the nearest.
int Tactics::rank(const View& v, bool goal_side) const {
  const bool rolling = !goal_side && std::hypot(v.ball_v.x, v.ball_v.y) > kRolling &&
                       !opponent_near(v, v.ball, kHeld) && !v.kickable;
  const int mine = rolling ? reach_cycles(v, v.me) : 0;
  int nearer = 0;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || u == f_->goalkeeper) continue;
    const Spot at = believed(v, u);
    if (goal_side && at.x > v.ball.x - 1) continue;
    if (rolling ? reach_cycles(v, at) + 1 < mine : distance(at, v.ball) + kMargin < v.ball_distance) ++nearer;
  }
  return nearer;
}

// The cycles a field player at `from` takes to come within reach of the rolling ball's way,
// dashing straight there from rest (View::kHorizon + 1 if it cannot before the ball stops or
// leaves the pitch).
int Tactics::reach_cycles(const View& v, Spot from) {
  double roll = 0, step = 1;
  for (int k = 0; k <= View::kHorizon; ++k) {
    const Spot p{v.ball.x + v.ball_v.x * roll, v.ball.y + v.ball_v.y * roll};
    if (std::abs(p.x) > rcss::kPitchHalfLength || std::abs(p.y) > rcss::kPitchHalfWidth) break;
    if (distance(from, p) - kOpponentReach <= dashed(k)) return k;
    roll += step;
    step *= kBallDecay;
  }
  return View::kHorizon + 1;
}

// Whether a field teammate seen lately is nearer the ball than this player.
bool Tactics::mate_seen_nearer(const View& v) const {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || u == f_->goalkeeper) continue;
    const std::optional<Spot> seen = v.mate(u, kMateMemory);
    if (seen && distance(*seen, v.ball) + kMargin < v.ball_distance) return true;
  }
  return false;
}

// Where teammate `u` is: where it was seen lately, else at its formation spot.
Spot Tactics::believed(const View& v, int u) const {
  if (const std::optional<Spot> seen = v.mate(u, kMateMemory)) return *seen;
  return f_->spot(u, v.ball);  // only when unseen: rank() asks this of every teammate
}

// In our half a ball out of kicking reach but well within a tackle's is tackled away from our
// goal, when an opponent is at it and the tackle pushes it hard enough upfield to matter
// (`contested`; a loose ball is better kicked a cycle later). The server's odds of failing: (ahead /
// tackle_dist)^6 + (aside / tackle_width)^6; a tackle, won or lost, then holds the player for
// tackle_cycles (10). Its push is tackle_power_rate * max_tackle_power * (1 - |dir| / 180) *
// (1 - 0.5 |ball's direction| / 180), nothing backward (max_back_tackle_power 0), and adds to
// the ball's velocity: of the directions in front, the one that sends the ball furthest upfield.
bool Tactics::tackle(const View& v, rcss::Commands& out, double fails, bool contested) {
  if (v.kickable || v.ball.x > 0 || v.w.ball_age() > 1) return false;
  if (contested && !opponent_near(v, v.ball, kHeld)) return false;
  const double a = v.ball_direction * kDeg;
  const double ahead = v.ball_distance * std::cos(a), aside = v.ball_distance * std::sin(a);
  if (ahead <= 0) return false;
  if (std::pow(ahead / kTackleDist, 6) + std::pow(std::abs(aside) / kTackleWidth, 6) > fails) return false;
  double best_dir = 0, best_x = -1e9;
  for (double dir = -90; dir <= 90; dir += 5) {
    const double push =
        kTacklePush * (1 - std::abs(dir) / 180) * (1 - 0.5 * std::abs(v.ball_direction) / 180);
    const double x = v.ball_v.x + push * v.s * std::cos((v.body + dir) * kDeg);  // our x after the push
    if (x > best_x) {
      best_x = x;
      best_dir = dir;
    }
  }
  if (contested && best_x < kTackleGain) return false;
  ++stats_.tackles;
  out.tackle(best_dir);
  return true;
}

// How hard this cycle's dashes may be, the rule set's included. rcssserver cuts a player's
// effort (what a dash achieves) once its stamina falls below effort_dec_thr (30% of 8000), and
// stops its recovery once the half's stamina capacity is spent, which a player dashing at full
// power every cycle does in a third of a half. So a player below a reserve above that threshold
// walks at the pace its stamina recovers; one near the ball or our goal runs at full power; the
// others dash no harder than what is left of the half's capacity allows on average.
double Tactics::dash_limit(const View& v) const {
  const double stamina = v.w.stamina();
  if (stamina < kStaminaReserve) return kRecoveryDash;
  if (v.ball_distance < kNearBall || v.ball.x < kPressLine) return 100;
  const int half = v.w.half_time_cycles();
  const double capacity = v.w.body().capacity;
  if (half <= 0 || capacity < 0) return 100;  // no halves, or a server without capacity
  const int left = std::max(half - v.w.time() % half, 1);
  return std::clamp((capacity + stamina - kStaminaReserve) / left, kRecoveryDash, 100.0);
}

// Run to where the rolling ball can first be reached: without turning if that is sooner.
void Tactics::go_to_ball(const View& v, rcss::Commands& out, double power) const {
  const View::Interception to = v.intercept(v.w.kickable_area() - 0.2);
  const double dir = distance(v.me, to.at) < 1 ? v.ball_direction : v.direction_to(to.at);
  if (to.without_turning)
    out.dash_at(dir, power);
  else
    run(dir, power, out);
}

// Turn to face the centre spot, unless within 10 degrees of it already.
void Tactics::face_centre(const View& v, rcss::Commands& out) {
  if (const double dir = v.direction_to({0, 0}); std::abs(dir) > 10) out.turn(dir);
}

// Run toward `dir` (relative to the body): a turn costs a cycle without moving, so within
// kRunAngle it dashes that way at once, slower by the server's dash rate for the angle
// (0.8 at 30 degrees), and turns only beyond.
void Tactics::run(double dir, double power, rcss::Commands& out) {
  if (std::abs(dir) > kRunAngle)
    out.turn(dir);
  else
    out.dash_at(std::abs(dir) < 3 ? 0 : dir, power);
}

// Go to `spot` and, once within `close` of it, face the ball. A near spot is reached by
// dashing sideways or back while facing the ball, so that the ball stays in view.
void Tactics::hold(const View& v, Spot spot, rcss::Commands& out, double close) const {
  const double d = distance(v.me, spot);
  const double dir = v.direction_to(spot);
  if (d < close || (d < kSideStep && std::abs(v.ball_direction) > 30)) {
    if (std::abs(v.ball_direction) > 20) out.turn(v.ball_direction);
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

bool Tactics::set_play(const View& v, rcss::Commands& out) {
  const rcss::RefereeCall call = v.w.play_mode();
  const PlayMode m = call.mode;
  // after offside and fouls the side named is the offender: the other side takes the kick
  const rcss::Side taker_side = m == PlayMode::Offside || m == PlayMode::Foul
                                    ? static_cast<rcss::Side>(-static_cast<int>(call.side))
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
    // beliefs can disagree so that nobody thinks it is nearest: after a while anyone near goes
    // (within kLateTakerRange after kSetPlayPatience cycles, twice as far after twice as long),
    // as does one that has seen no teammate nearer (teammates unseen are believed at their
    // spots, which a team caught upfield has left: a kick-in 56 m from the nearest was dropped)
    const int age = v.w.time() - mode_start_;
    const bool late = age > kSetPlayPatience &&
                      (v.ball_distance < kLateTakerRange * age / kSetPlayPatience || !mate_seen_nearer(v)) &&
                      !mate_at_ball(v);
    // two takers at the ball kick it at once, and their kicks add up (41 of our 187 free kicks
    // and kick-ins in 16 full matches): of two there, one leaves it (other_taker_at_ball)
    const bool mine =
        m == PlayMode::KickOff ? v.unum == f_->kick_off_taker()
        : keeper_kicks         ? v.unum == f_->goalkeeper
                       : v.unum != f_->goalkeeper && (late || rank(v, false) == 0) && !other_taker_at_ball(v);
    if (mine) {
      count(Role::Taker);
      // a short run, with the wait to get its breath back: not held to the half's stamina budget
      if (v.w.stamina() >= kStaminaReserve) out.limit_dash(100);
      // a set play is taken once: step in until the ball is surely within reach
      const bool sure = v.kickable && v.ball_distance < v.w.kickable_area() - kSureKick;
      if (sure && age < kRestartWait) {  // the team reaches its spots meanwhile
        if (keeper_kicks)
          face_centre(v, out);
        else if (std::abs(v.ball_direction) > 10)
          out.turn(v.ball_direction);  // kicks best ahead
      } else if (sure) {
        take_kick(v, out);
        set_kick_step_ = v.w.step();
      } else {
        go_to_ball(v, out, v.ball_distance > 3 ? 100 : 30);
      }
      return true;
    }
  }
  Spot spot =
      v.unum == f_->goalkeeper ? f_->home[static_cast<std::size_t>(v.unum)] : f_->spot(v.unum, v.ball);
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
  hold(v, spot, out, 1.5);
  return true;
}

// The kick that makes the ball leave toward `dir` (degrees off the body) at `speed` metres a
// cycle, or as fast as one kick can send it that way. A kick adds to the ball's velocity,
// weakened by where the ball lies (WorldModel::kick_rate): a kick aimed straight at where it
// should go sends a rolling ball elsewhere.
Tactics::Kick Tactics::plan_kick(const View& v, double dir, double speed) const {
  const double rate = v.w.kick_rate();
  const double max_accel = std::min(100 * rate, v.w.ball_accel_max());
  // the ball's velocity now, in the body's frame (x ahead, y to the right)
  const double decay = std::pow(kBallDecay, std::max(v.w.ball_age(), 0));
  const double gx = v.s * v.ball_v.x * decay, gy = v.s * v.ball_v.y * decay, b = v.body * kDeg;
  const double bx = gx * std::cos(b) + gy * std::sin(b), by = -gx * std::sin(b) + gy * std::cos(b);
  const double ux = std::cos(dir * kDeg), uy = std::sin(dir * kDeg);
  const double cap = std::min(speed, v.w.ball_speed_max());
  Kick k{fastest_departure(max_accel, bx, by, ux, uy, cap).value_or(cap), 0, 0, true};
  const double ax = k.speed * ux - bx, ay = k.speed * uy - by, accel = std::hypot(ax, ay);
  k.exact = accel <= max_accel + 1e-9;
  k.power = std::min(accel, max_accel) / rate;
  k.direction = std::atan2(ay, ax) / kDeg;
  return k;
}

void Tactics::kick_to(const View& v, double dir, double speed, rcss::Commands& out) const {
  const Kick k = plan_kick(v, dir, speed);
  out.kick_at(k.direction, k.power);
}

// Kick the ball toward `to` at `speed`. A ball lying beside or behind the body leaves at little
// more than half the speed of one lying just ahead, so when one kick falls well short and no
// opponent can get at the ball meanwhile, the kick is made in two: the first lays the ball
// just ahead of where the body will be, the second kicks it from there.
void Tactics::kick_well(const View& v, Spot to, double speed, rcss::Commands& out) {
  ++stats_.kicks;
  const double dir = v.bearing(v.ball, to);
  const double one = plan_kick(v, dir, speed).speed;
  const bool laid_last = v.w.step() == laid_step_ + 1;
  if (!laid_last && v.w.play_mode().mode == PlayMode::PlayOn && !opponent_near(v, v.ball, kLayRoom)) {
    if (const std::optional<Lay> lay = lay_spot(v, to, speed); lay && lay->speed > one + kKickShort) {
      const Kick k = plan_kick(v, v.bearing(v.ball, lay->at), distance(v.ball, lay->at));
      laid_step_ = v.w.step();
      ++stats_.kicks_in_two;
      out.kick_at(k.direction, k.power);
      return;
    }
  }
  kick_to(v, dir, speed, out);
}

// Where this player's body is next cycle if it does not dash (it moves by its velocity).
Spot Tactics::next_place(const View& v) {
  const double mine =
      ((v.w.body().has_speed_direction ? v.w.body().speed_direction : 0) + v.w.pose().head()) * kDeg;
  return {v.me.x + v.s * v.w.speed() * std::cos(mine), v.me.y + v.s * v.w.speed() * std::sin(mine)};
}

// Of the spots ahead of the body next cycle that one kick can lay the ball on, the one from
// which a second kick sends it fastest toward `to`, if any.
std::optional<Tactics::Lay> Tactics::lay_spot(const View& v, Spot to, double speed) const {
  const Spot next = next_place(v);
  std::optional<Lay> best;
  for (const double r : {0.5, 0.7})
    for (double a = -60; a <= 60; a += 15) {
      const double heading = (v.body + a) * kDeg;  // global: a step that way is s times it in ours
      const Spot spot{next.x + v.s * r * std::cos(heading), next.y + v.s * r * std::sin(heading)};
      if (!plan_kick(v, v.bearing(v.ball, spot), distance(v.ball, spot)).exact) continue;
      if (const double sp = lay_speed(v, next, spot, to, speed); !best || sp > best->speed)
        best = Lay{spot, sp};
    }
  return best;
}

// The speed a second kick sends toward `to` a ball laid at `spot` by one kick this cycle: it
// still rolls the lay's way at kBallDecay of the lay's speed, and the kick rate is that of the
// spot relative to the body at `next`, where it is next cycle.
double Tactics::lay_speed(const View& v, Spot next, Spot spot, Spot to, double speed) const {
  const double rate = v.w.kick_rate(distance(next, spot), v.bearing(next, spot));
  const double max_accel = std::min(100 * rate, v.w.ball_accel_max());
  const double bx = kBallDecay * (spot.x - v.ball.x), by = kBallDecay * (spot.y - v.ball.y);
  const double len = std::max(distance(spot, to), 0.1);
  const double ux = (to.x - spot.x) / len, uy = (to.y - spot.y) / len;
  return fastest_departure(max_accel, bx, by, ux, uy, std::min(speed, v.w.ball_speed_max())).value_or(0);
}

// Shoot where their goalkeeper is furthest from reaching when a shot is on (`shot`); else pass
// to the open teammate furthest forward within reach (at a kick-off, backward too); else clear
// toward the nearer wing, upfield.
void Tactics::take_kick(const View& v, rcss::Commands& out) {
  if (shot(v)) {
    kick_well(v, shot_target(v).at, v.w.ball_speed_max(), out);
    return;
  }
  // a field player's free kick or kick-in in our half goes short: helios-base, kept 9.15 m off,
  // reached a long one first (it had the ball next after 37% of our set plays, 14% since)
  const PlayMode mode = v.w.play_mode().mode;
  const bool restart = mode != PlayMode::PlayOn && mode != PlayMode::KickOff && mode != PlayMode::GoalKick;
  if (restart && v.unum != f_->goalkeeper && v.ball.x < 0) {
    if (const std::optional<Spot> to = short_pass_target(v)) {
      kick_well(v, *to, kArrival + (1 - kBallDecay) * distance(*to, v.ball), out);
      return;
    }
  }
  // in play, a pass that a teammate meets before any opponent seen lately could get to it
  if (mode == PlayMode::PlayOn)
    if (const std::optional<Roll> pass = pass_way(v)) {
      play_pass(*pass, v, out);
      return;
    }
  if (const std::optional<Spot> to = pass_target(v)) {
    // slowing to kArrival; a goal kick as fast as it goes, to leave the area before the referee
    // drops the ball (a slow one, taken after the wait, stopped short of the area's edge)
    // a field player's set-play pass too: with one taker, the slower pass conceded 9.5 a match
    // over 8 full matches, this one 8.25 (perhaps the second taker's kick had sped the ball up)
    const PlayMode m = v.w.play_mode().mode;
    const bool fast = m == PlayMode::GoalKick ||
                      (m != PlayMode::PlayOn && m != PlayMode::KickOff && v.unum != f_->goalkeeper);
    kick_well(v, *to, fast ? v.w.ball_speed_max() : kArrival + (1 - kBallDecay) * distance(*to, v.ball), out);
    return;
  }
  const Spot wing{std::min(v.ball.x + 30, rcss::kPitchHalfLength), v.ball.y < 0 ? -28.0 : 28.0};
  kick_well(v, wing, v.w.ball_speed_max(), out);
}

// The open teammate furthest forward within 5-30 m of the ball and ahead of it (at a kick-off,
// behind it too; at a goal kick, outside our area), if any.
std::optional<Spot> Tactics::pass_target(const View& v) const {
  const bool kick_off = v.w.play_mode().mode == PlayMode::KickOff;
  const bool goal_kick = v.w.play_mode().mode == PlayMode::GoalKick;
  std::optional<Spot> target;
  double best = kick_off ? -rcss::kPitchHalfLength : v.ball.x + 3;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || u == f_->goalkeeper) continue;
    const Spot at = believed(v, u);
    if (goal_kick && in_our_area(at)) continue;  // a goal kick must leave the area before anyone plays it
    const double d = distance(at, v.ball);
    if (d > 5 && d < 30 && at.x > best && open(v, at)) {
      best = at.x;
      target = at;
    }
  }
  return target;
}

// A dribble: the ball kicked a few metres ahead for this player to meet again, the way that
// gains most ground upfield of those where no opponent seen lately could get within a tackle
// of the ball on its way first. The kick is this cycle, so this player has one dash less than
// the ball has cycles of roll.
std::optional<Tactics::Roll> Tactics::dribble_way(const View& v) const {
  const double reach = v.w.kickable_area() - kSureKick;
  static const std::vector<double> ways = [] {
    std::vector<double> w;
    for (double way = -kDribbleWide; way <= kDribbleWide; way += 15) w.push_back(way);
    return w;
  }();
  const std::vector<Threat> them = threats(v, false);
  return best_roll(v, them, ways, {0.6, 0.8, 1.0, 1.2}, kDribbleCycles, -kDribbleBack, false,
                   [&](Spot p, int c) {
                     const double to = v.direction_to(p);
                     const int turns = v.turn_cycles(to);
                     const double run = turns > 0 ? dashed(c - 1 - turns) : dash_rate(to) * dashed(c - 1);
                     return c - 1 - turns >= 0 && distance(v.me, p) - reach <= run;
                   });
}

void Tactics::play_pass(const Roll& pass, const View& v, rcss::Commands& out) {
  ++stats_.kicks;
  ++stats_.passes;
  kick_to(v, pass.direction, pass.speed, out);
}

// A pass: of the kicks toward each field teammate 3-35 m away (where it is believed to be) or
// 5 or 10 degrees aside, at 1.2-2.8 m a cycle, the one that a teammate, turning once and running,
// meets before any opponent seen lately could get to the ball, the furthest upfield of those
// met upfield of the ball.
std::optional<Tactics::Roll> Tactics::pass_way(const View& v) const {
  const double reach = v.w.kickable_area() - kSureKick;
  const std::vector<Threat> them = threats(v, true);
  std::optional<Roll> best;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || u == f_->goalkeeper) continue;
    const Spot at = believed(v, u);
    const double d = distance(at, v.ball);
    if (d < kPassMin || d > kPassMax) continue;
    const double to = std::atan2(at.y - v.ball.y, at.x - v.ball.x) / kDeg;
    const std::optional<Roll> pass =
        best_roll(v, them, {to - 10, to - 5, to, to + 5, to + 10}, {1.2, 1.6, 2.0, 2.4, 2.8}, View::kHorizon,
                  best ? best->at.x - v.ball.x : 0, true,
                  [&](Spot p, int c) { return distance(at, p) - reach <= dashed(c - 1); });
    if (pass) best = pass;
  }
  return best;
}

// Of the kicks sending the ball along `ways` (degrees off upfield, ours) at `speeds`, the one
// that `meets` (the ball's place and cycle of roll) says is met within `cycles` furthest
// upfield, gaining more than `least` metres, where none of `them` gets to the ball on its way
// first (beaten_to), nor to the meeting a cycle later.
std::optional<Tactics::Roll> Tactics::best_roll(const View& v, const std::vector<Threat>& them,
                                                const std::vector<double>& ways,
                                                std::initializer_list<double> speeds, int cycles,
                                                double least, bool pass,
                                                const std::function<bool(Spot, int)>& meets) const {
  std::optional<Roll> best;
  double best_gain = least;
  for (const double way : ways) {
    const double ux = std::cos(way * kDeg), uy = std::sin(way * kDeg);
    const double dir = v.bearing(v.ball, {v.ball.x + 10 * ux, v.ball.y + 10 * uy});
    for (const double speed : speeds) {
      if (!plan_kick(v, dir, speed).exact) continue;
      double roll = 0, step = speed;
      for (int c = 1; c <= cycles; ++c) {
        roll += step;
        step *= kBallDecay;
        const Spot p{v.ball.x + roll * ux, v.ball.y + roll * uy};
        if (std::abs(p.x) > rcss::kPitchHalfLength - 1 || std::abs(p.y) > rcss::kPitchHalfWidth - 1 ||
            in_our_area(p) || beaten_to(them, p, c, pass))
          break;
        if (!meets(p, c)) continue;
        if (!beaten_to(them, p, c + 1, pass) && p.x - v.ball.x > best_gain) {
          best_gain = p.x - v.ball.x;
          best = Roll{dir, speed, c, p};
        }
        break;
      }
    }
  }
  return best;
}

// The opponents seen lately (and the players seen just now without a number, close by), each
// with the metres it may have gone unseen (0.5 a cycle): those seen in the last kOpponentMemory
// cycles, or for a `pass` kPassMemory, since a pass goes further than a dribble: with 10,
// helios-base took 44% of our passes in play, with 30 39% (of those, 191 of 440 in 24 matches
// by a player the passer had not seen in the last 30 cycles).
std::vector<Tactics::Threat> Tactics::threats(const View& v, bool pass) const {
  std::vector<Threat> t;
  for (int o = 1; o <= kTeamSize; ++o) {
    const rcss::Mate& seen = v.w.opponent(o);
    const int age = v.w.step() - seen.seen_step;
    if (seen.seen_step >= 0 && age <= (pass ? kPassMemory : kOpponentMemory))
      t.push_back({{v.s * seen.at.x, v.s * seen.at.y}, 0.5 * age});
  }
  if (v.w.step() - v.w.close_step() <= 1)
    for (const Spot& c : v.w.close_players()) t.push_back({{v.s * c.x, v.s * c.y}, 0});
  return t;
}

// Whether one of `threats` could come within a tackle of `at` within `cycles`, at a fast type's
// top speed; of a `pass`, which rolls fast, within kicking reach (or a sure tackle's), starting
// from rest a cycle late, when it sees the kick.
bool Tactics::beaten_to(const std::vector<Threat>& threats, Spot at, int cycles, bool pass) {
  const double reach =
      (pass ? kPassReach : kTackleDist) + kOpponentSpeed * (pass ? dashed(cycles - 1) : cycles);
  for (const Threat& t : threats) {
    const double dx = t.at.x - at.x, dy = t.at.y - at.y, r = reach + t.slack;
    if (dx * dx + dy * dy <= r * r) return true;
  }
  return false;
}

// The nearest open teammate 5-20 m from the ball, outside our area and no more than 5 m nearer
// our goal line, if any.
std::optional<Spot> Tactics::short_pass_target(const View& v) const {
  std::optional<Spot> target;
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum || u == f_->goalkeeper) continue;
    const Spot at = believed(v, u);
    const double d = distance(at, v.ball);
    if (d > 5 && d < kShortPass && at.x > v.ball.x - kShortBack && !in_our_area(at) && open(v, at) &&
        (!target || d < distance(*target, v.ball)))
      target = at;
  }
  return target;
}

// The point of their goal line (and by how many metres) that their goalkeeper (base teams' wear 1; where it
// was seen lately, else in the middle of the goal) is furthest from reaching in time: the ball is taken to
// leave at kShotSpeed, and the keeper to run at it from rest, catching within kCatchReach.
Tactics::Shot Tactics::shot_target(const View& v) const {
  const Spot keeper = v.opponent(1, kOpponentMemory).value_or(Spot{rcss::kPitchHalfLength - 1, 0});
  Shot best{{rcss::kPitchHalfLength, 0}, -1e9};
  for (int i = -4; i <= 4; ++i) {
    const Spot aim{rcss::kPitchHalfLength, kShotAim * i / 4};
    const double len = std::max(distance(v.ball, aim), 0.1);
    const double ux = (aim.x - v.ball.x) / len, uy = (aim.y - v.ball.y) / len;
    const double along = std::clamp((keeper.x - v.ball.x) * ux + (keeper.y - v.ball.y) * uy, 0.0, len);
    const double aside = distance(keeper, {v.ball.x + along * ux, v.ball.y + along * uy});
    int cycles = 0;  // until the ball passes the keeper's nearest point of its way
    for (double rolled = 0, speed = kShotSpeed; rolled < along && cycles < 50; ++cycles) {
      rolled += speed;
      speed *= kBallDecay;
    }
    const double margin = aside - kCatchReach - dashed(cycles);
    if (margin > best.margin) best = {aim, margin};
  }
  return best;
}

// Whether to shoot: near their goal always, from further out when the keeper cannot get there
// (it starts a cycle late, having to see the kick first).
bool Tactics::shot(const View& v) const {
  const double d = distance(v.ball, {rcss::kPitchHalfLength, 0});
  return d < kShotRange || (d < kLongShot && shot_target(v).margin > -kKeeperLag);
}

// Whether the way from the ball to a teammate at `to` is clear of the opponents seen lately:
// none within kOpen of the receiver, or of the line to it short of the receiver.
bool Tactics::open(const View& v, Spot to) const {
  const double len = std::max(distance(v.ball, to), 0.1);
  const double ux = (to.x - v.ball.x) / len, uy = (to.y - v.ball.y) / len;
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = v.opponent(o, kOpponentMemory);
    if (!seen) continue;
    const Spot at = *seen;
    const double along = (at.x - v.ball.x) * ux + (at.y - v.ball.y) * uy;
    const double aside = std::abs(-(at.x - v.ball.x) * uy + (at.y - v.ball.y) * ux);
    if (distance(at, to) < kOpen || (along > 0 && along < len && aside < kOpen * along / len)) return false;
  }
  return true;
}

bool Tactics::keeper(const View& v, rcss::Commands& out) {
  count(Role::Keeper);
  const bool in_area = in_our_area(v.ball);
  // the back-pass rule: a ball a teammate played last is kicked, not caught
  const bool may_catch = v.w.last_touch() != rcss::WorldModel::Touch::Mate;
  // a catch is sure within catchable_length and may fail out to catchable_length_max (a failed
  // one bans catches for 5 cycles): a ball not surely catchable next cycle is tried now
  const Spot next{v.ball.x + v.ball_v.x, v.ball.y + v.ball_v.y};
  const double sure = v.w.catchable_length() - 0.1;
  const bool now_or_never = distance(v.me, next) > sure;
  const bool catchable =
      v.ball_distance < sure || (now_or_never && v.ball_distance < v.w.catchable_length_max() - 0.1);
  if (in_area && may_catch && catchable && catch_ban_ == 0) {
    // the server clamps the catch to the body's front half; its area, catchable_area_w (1 m)
    // wide, still takes a ball a little behind the side
    const double dir = std::clamp(v.ball_direction, -kMaxCatchAngle, kMaxCatchAngle);
    if (std::abs(v.ball_distance * std::sin((v.ball_direction - dir) * kDeg)) > kCatchAside) {
      out.turn(v.ball_direction);
      return true;
    }
    out.catch_ball(dir);
    catch_ban_ = 6;  // the server bans catches for catch_ban_cycle (5) after any try
    ++stats_.catch_tries;
    return true;
  }
  if (in_area && v.kickable) {
    if (keeper_rules_) return false;
    take_kick(v, out);
    return true;
  }
  // a shot out of catching reach now and past it by the next cycle is tackled away if the odds
  // are fair: a tackle reaches further ahead than a catch
  if (in_area && v.ball_v.x < -1 && distance(v.me, next) > v.w.catchable_length_max() &&
      tackle(v, out, kKeeperTackleFails, false))
    return true;
  // a loose ball in the area, one rolling into it, and one at an opponent's feet close by in
  // the goal area are the keeper's; a ball an opponent holds elsewhere is left to the defence,
  // since running at it would open the goal to a shot
  const View::Interception catching = v.intercept(v.w.catchable_length() - 0.2);
  const Spot to = catching.at;
  const bool rolling_in = v.ball_v.x < -1 && in_our_area(to);
  const bool loose = !opponent_near(v, v.ball, kHeld);
  const bool in_goal_area = v.ball.x < kGoalAreaX && std::abs(v.ball.y) < kGoalAreaY;
  // a dribbler's ball is loose between its kicks: the keeper that runs at one it cannot reach
  // first leaves the goal open to the shot that follows
  const bool first = heading_in(v) || first_there(v, catching.at, catching.cycles);
  if (first && ((in_area && loose) || (in_goal_area && v.ball_distance < kKeeperRush) || rolling_in)) {
    if (keeper_rules_ && !rolling_in) return false;
    const double dist = distance(v.me, to);
    if (dist < kKeeperWait) {  // on the ball's way already: running at it would let it pass
      if (std::abs(v.ball_direction) > 60) out.turn(v.ball_direction);
      return true;
    }
    const double dir = v.direction_to(to);
    if (catching.without_turning)
      out.dash_at(dir, 100);
    else
      run(dir, 100, out);
    return true;
  }
  // on the line that halves the angle the goal makes at the ball, a little out as the ball
  // comes nearer (nearer the ball, the goal's angle is smaller)
  const Spot post_a{-rcss::kPitchHalfLength, -kGoalHalfWidth},
      post_b{-rcss::kPitchHalfLength, kGoalHalfWidth};
  const double da = std::max(distance(v.ball, post_a), 0.1), db = std::max(distance(v.ball, post_b), 0.1);
  const double bx = (post_a.x - v.ball.x) / da + (post_b.x - v.ball.x) / db;
  const double by = (post_a.y - v.ball.y) / da + (post_b.y - v.ball.y) / db;
  // where the halving line meets the goal line
  const double gy =
      std::abs(bx) < 1e-6 ? v.ball.y : v.ball.y + by * (-rcss::kPitchHalfLength - v.ball.x) / bx;
  const Spot line{-rcss::kPitchHalfLength, std::clamp(gy, -kGoalHalfWidth, kGoalHalfWidth)};
  hold(v, toward(line, v.ball, std::clamp(distance(v.ball, line) * 0.2, 1.0, 4.0)), out, 0.7);
  return true;
}

// Whether this player gets to where it meets the ball before every opponent seen lately (at
// a fast type's top speed, kicking from 1 m).
bool Tactics::first_there(const View& v, Spot at, int cycles) const {
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = v.opponent(o, 2);
    if (seen && (distance(*seen, at) - kOpponentReach) / kOpponentSpeed < cycles) return false;
  }
  return true;
}

// Whether the ball rolls into our goal if nobody touches it.
bool Tactics::heading_in(const View& v) {
  if (v.ball_v.x >= -0.1) return false;
  // a rolling ball goes v / (1 - decay) in all
  if (v.ball.x + v.ball_v.x / (1 - kBallDecay) > -rcss::kPitchHalfLength) return false;
  const double y = v.ball.y + v.ball_v.y / v.ball_v.x * (-rcss::kPitchHalfLength - v.ball.x);
  return std::abs(y) < kGoalHalfWidth;
}

// Whether a teammate was seen lately within kicking reach of the ball (a taker waiting there).
bool Tactics::mate_at_ball(const View& v) const {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == v.unum) continue;
    const std::optional<Spot> seen = v.mate(u, kMateMemory);
    if (seen && distance(*seen, v.ball) < kMateAtBall) return true;
  }
  return false;
}

// Whether another taker is at the ball of our set play: a field teammate with a lower number
// seen in the last few cycles within kicking reach of it, or a player nearer it seen just now
// without a number (within 3 m outside the view cone; the opponents keep 9.15 m away).
bool Tactics::other_taker_at_ball(const View& v) const {
  for (int u = 1; u < v.unum; ++u) {
    if (u == f_->goalkeeper) continue;
    const std::optional<Spot> seen = v.mate(u, kTakerMemory);
    if (seen && distance(*seen, v.ball) < kMateAtBall) return true;
  }
  if (v.w.step() - v.w.close_step() > 1) return false;
  for (const Spot& p : v.w.close_players()) {
    const Spot at{v.s * p.x, v.s * p.y};
    if (distance(at, v.ball) < std::min(kMateAtBall, v.ball_distance - kCloser)) return true;
  }
  return false;
}

// Whether an opponent seen in the last two cycles is within `radius` of `p`.
bool Tactics::opponent_near(const View& v, Spot p, double radius) const {
  for (int o = 1; o <= kTeamSize; ++o) {
    const std::optional<Spot> seen = v.opponent(o, 2);
    if (seen && distance(*seen, p) < radius) return true;
  }
  return false;
}

}  // namespace team
