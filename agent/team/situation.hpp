// A team player's view of this cycle, in our coordinates (our goal at x = -52.5), and the world
// queries every role asks: who is nearest the ball, who gets to it first and in how many
// cycles, where teammates and opponents are believed to be. Built once a cycle from the world
// model (rcss/world.hpp) and the formation, with the server's parameters as it sent them.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "rcss/world.hpp"
#include "team/formation.hpp"

namespace team {

using rcss::Spot;

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr int kBallForget = 30;      // cycles after which an unseen ball's place is not trusted
inline constexpr int kMateMemory = 20;      // cycles a teammate is believed where it was seen
inline constexpr int kOpponentMemory = 10;  // cycles an opponent is believed where it was seen
inline constexpr int kPassMemory = 30;      // the same for a pass, which goes further (see threats)
inline constexpr double kHeld = 2;          // metres: an opponent this near the ball holds it
inline constexpr double kSureKick = 0.2;    // metres inside the kickable distance, for the see's noise
inline constexpr double kPressLine = -25;   // metres: behind it a ball is passed, dribbled out or cleared
inline constexpr double kFinalThird = rcss::kPitchHalfLength / 3;  // metres: their third begins
inline constexpr double kRunAngle = 35;  // degrees: a target this far aside is run to without turning
inline constexpr double kAreaX = -rcss::kPitchHalfLength + 16.5, kAreaY = 20.16;  // our penalty area

inline double distance(Spot a, Spot b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline bool in_our_area(Spot p) { return p.x < kAreaX && std::abs(p.y) < kAreaY; }
// The point `by` metres from `from` toward `to`.
Spot toward(Spot from, Spot to, double by);
// rcssserver 19's dash rate for a dash `dir` degrees off the body.
double dash_rate(double dir);
// The speed after one more full-power dash for a player of type `p`.
double next_speed(double speed, const rcss::PlayerPhysics& p);

// An opponent as a threat to the ball: where it was seen, and how far it may have gone since.
struct Threat {
  Spot at;                     // ours
  double slack;                // metres
  std::optional<double> body;  // where its body faced, ours (degrees), when seen in the last two cycles
};

struct Situation {
  const rcss::WorldModel& w;
  const Formation& f;
  double s;  // +1 on the left, -1 on the right: ours = s * global
  int unum;
  Spot me;
  double body;  // global body direction
  bool ball_known;
  Spot ball, ball_v;                     // the ball's velocity as estimated from its last sightings
  double ball_distance, ball_direction;  // direction relative to the body
  bool kickable;
  double decay;  // the server's ball_decay
  // How many field teammates are nearer the ball than this player (0: it is the nearest), and
  // the same counting only those between the ball and our goal line.
  int ball_rank = 0, goal_side_rank = 0;
  // Cycles until the ball, or its way, is reached: by the quickest of our field players (this
  // one included) and by the quickest opponent seen lately (kHorizon + 1: not before it stops).
  int our_reach = 0, their_reach = 0;
  // We have the ball, or will first: with no opponent seen lately, only when about to.
  bool ours() const { return their_reach <= kHorizon ? our_reach <= their_reach : our_reach <= 3; }
  // Of the teammates seen lately, the one nearest the ball, this player aside (0: none seen):
  // the one to listen to.
  int nearest_mate = 0;
  // The receive point of a pass a teammate said it played to this player in the last few
  // cycles of this play mode, if one did.
  std::optional<Spot> pass_to_me;
  // Our offside line: the x of their second-last player (the last defender in front of their
  // goalkeeper) among those seen lately, or as a teammate said it, never behind the ball or
  // the halfway line. `line_known`: seen or heard lately; `seen_line`: this player saw it.
  double offside_line = 0;
  bool line_known = false, seen_line = false;

  Situation(const rcss::WorldModel& world, const Formation& formation);

  double direction_to(Spot p) const { return bearing(me, p); }  // relative to the body, degrees
  double bearing(Spot from, Spot to) const {
    return rcss::normalize_deg(std::atan2(s * (to.y - from.y), s * (to.x - from.x)) / kDeg - body);
  }
  bool our(rcss::Side side) const { return side == w.side(); }
  Spot ours(const rcss::Spot& global) const { return {s * global.x, s * global.y}; }

  // The first place on the rolling ball's way that this player can reach in time to come
  // within `reach` of it, and whether it gets there sooner dashing that way at once (at the
  // server's reduced rate for the angle) than turning first. A ball it cannot reach before it
  // leaves the pitch or comes to rest: the place on its way inside the pitch that it falls
  // least short of (`cycles` stays kHorizon).
  static constexpr int kHorizon = 40;
  struct Interception {
    Spot at;
    bool without_turning = false;
    int cycles = kHorizon;
  };
  Interception intercept(double reach) const;
  // Cycles of turning before the body faces `dir` (degrees off it) to within kRunAngle.
  int turn_cycles(double dir) const;
  // Metres covered in `cycles` full-power dashes from rest by the default player type.
  double dashed(int cycles) const;

  std::optional<Spot> opponent(int o, int memory) const { return lately(w.opponent(o), memory); }
  std::optional<Spot> mate(int u, int memory) const { return lately(w.mate(u), memory); }
  std::optional<Spot> lately(const rcss::Mate& seen, int memory) const;
  // Where teammate `u` is: where it was seen lately, else at its formation spot.
  Spot believed(int u) const;
  // Whether a player was frozen by its tackle when last seen, in the last two cycles: it cannot
  // go for the ball for up to tackle_cycles more.
  bool frozen(const rcss::Mate& seen) const {
    return seen.tackling_step >= 0 && seen.tackling_step == seen.seen_step && w.step() - seen.seen_step <= 2;
  }
  // The cycles a field player at `from` takes to come within reach of the rolling ball's way,
  // dashing straight there from rest.
  int reach_cycles(Spot from) const;
  bool mate_seen_nearer() const;
  // Whether a teammate was seen lately within kicking reach of the ball (a taker waiting there).
  bool mate_at_ball() const;
  // Whether another of our takers is at the ball of our set play.
  bool other_taker_at_ball() const;
  // Whether a field teammate with a lower number, seen in the last two cycles, has the ball
  // within its kicking reach: of two at the ball, that one plays it.
  bool mate_kicks_first() const;
  // Whether an opponent seen in the last two cycles is within `radius` of `p`.
  bool opponent_near(Spot p, double radius) const;
  // Whether this player gets to `at` in `cycles` before every opponent seen just now.
  bool first_there(Spot at, int cycles) const;
  // Whether the ball rolls into our goal if nobody touches it.
  bool heading_in() const;
  // The opponents seen lately, named or not (for a `pass`, over a longer memory), and the
  // players seen just now without a team, close by.
  std::vector<Threat> threats(bool pass) const;
  // Whether one of `threats` could come within a tackle of `at` within `cycles` (of a `pass`,
  // within kicking reach, from rest a cycle late).
  bool beaten_to(const std::vector<Threat>& threats, Spot at, int cycles, bool pass) const;
  // How many metres the nearest of `threats` is short of reaching a pass's ball at `at` within
  // `cycles` (negative: it gets there), by beaten_to's reach.
  double pass_margin(const std::vector<Threat>& threats, Spot at, int cycles) const;
  // Whether `t` could play a ball at `p` next cycle, this player's body at `shield`: a cycle's run
  // (which cannot go through that body) brings it within kicking reach, or a tackle from where
  // it then stands takes the ball more than `chance` of the time. A tackle reaches only ahead
  // of the body, so one seen facing elsewhere must turn first; one unseen is taken to face `p`.
  bool could_play_next(const Threat& t, Spot p, Spot shield, double chance) const;

 private:
  int rank(bool goal_side) const;
  // Whether a field teammate numbered below this player, seen in the last `memory` cycles, was
  // within `radius` of the ball.
  bool lower_mate_at_ball(double radius, int memory) const;
  double line_of_seen();
  // How near a ball an opponent must be to get to it within `cycles`: within a tackle, or for
  // a `pass` within kicking reach from rest a cycle late, at the fastest type's pace.
  double taking_reach(int cycles, bool pass) const;
  std::array<double, 64> run_{};  // metres covered in k full-power dashes from rest
  double opponent_speed_;         // the fastest type's top speed
  double opponent_reach_;         // the widest kicking reach of the types
};

}  // namespace team
