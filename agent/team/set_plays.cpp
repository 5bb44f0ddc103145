#include <algorithm>
#include <cstddef>
#include <optional>

#include "team/planner.hpp"
#include "team/set_plays.hpp"

namespace team {
namespace {
using rcss::PlayMode;
constexpr double kKeepAway = 10;  // metres from the ball on their set plays (the rules say 9.15)
// Our set plays are taken once the teammates the taker sees stand at their spots, at the earliest
// after kRestartEarliest cycles, at the latest after kRestartLatest: waiting longer took playing
// time from the opponent as a defence (the referee drops the ball at 100).
constexpr int kRestartEarliest = 10;
constexpr int kRestartLatest = 30;
constexpr double kInPlace = 3;          // metres from its spot: a teammate is in place
constexpr int kInPlaceSeen = 3;         // cycles: teammates seen this lately count
constexpr int kSetPlayPatience = 25;    // cycles of our set play before anyone near takes it
constexpr double kLateTakerRange = 30;  // metres
// Whether every teammate seen lately stands within kInPlace of its set-play spot.
bool team_in_place(const Situation& s) {
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == s.unum) continue;
    const std::optional<Spot> seen = s.mate(u, kInPlaceSeen);
    const Spot spot = u == s.f.goalkeeper ? s.f.home[static_cast<std::size_t>(u)] : s.f.spot(u, s.ball);
    if (seen && distance(*seen, spot) > kInPlace) return false;
  }
  return true;
}
}  // namespace

bool set_play(const Situation& s, Memory& m, rcss::Commands& out) {
  const rcss::RefereeCall call = s.w.play_mode();
  const PlayMode mode = call.mode;
  // after offside and fouls the side named is the offender: the other side takes the kick
  const rcss::Side taker_side = mode == PlayMode::Offside || mode == PlayMode::Foul
                                    ? static_cast<rcss::Side>(-static_cast<int>(call.side))
                                    : call.side;
  const bool kick = mode == PlayMode::KickOff || mode == PlayMode::KickIn || mode == PlayMode::FreeKick ||
                    mode == PlayMode::CornerKick || mode == PlayMode::GoalKick ||
                    mode == PlayMode::GoalieCatch || mode == PlayMode::Offside || mode == PlayMode::Foul;
  if (!kick) {  // half time, time up, a drop ball about to be play on
    m.count(Duty::Setup);
    return true;
  }
  const bool keeper_kicks = mode == PlayMode::GoalKick || mode == PlayMode::GoalieCatch ||
                            (mode == PlayMode::FreeKick && in_our_area(s.ball) && s.f.goalkeeper > 0);
  if (s.our(taker_side)) {
    // beliefs can disagree so that nobody thinks it is nearest: after a while anyone near goes
    // (within kLateTakerRange after kSetPlayPatience cycles, twice as far after twice as long),
    // as does one that has seen no teammate nearer (teammates unseen are believed at their
    // spots, which a team caught upfield has left: a kick-in 56 m from the nearest was dropped)
    const int age = s.w.time() - m.mode_start;
    const bool late = age > kSetPlayPatience &&
                      (s.ball_distance < kLateTakerRange * age / kSetPlayPatience || !s.mate_seen_nearer()) &&
                      !s.mate_at_ball();
    // two takers at the ball kick it at once, and their kicks add up (41 of our 187 free kicks
    // and kick-ins in 16 full matches): of two there, one leaves it (other_taker_at_ball)
    const bool mine =
        mode == PlayMode::KickOff ? s.unum == s.f.kick_off_taker()
        : keeper_kicks            ? s.unum == s.f.goalkeeper
                       : s.unum != s.f.goalkeeper && (late || s.ball_rank == 0) && !s.other_taker_at_ball();
    if (mine) {
      m.count(Duty::Taker);
      // a short run, with the wait to get its breath back: not held to the half's stamina budget
      if (s.w.stamina() >= kStaminaReserve) out.limit_dash(100);
      // a set play is taken once: step in until the ball is surely within reach
      const bool sure = s.kickable && s.ball_distance < s.w.kickable_area() - kSureKick;
      const bool wait = age < kRestartEarliest || (age < kRestartLatest && !team_in_place(s));
      if (sure && wait) {  // the team reaches its spots meanwhile
        if (keeper_kicks)
          face_centre(s, out);
        else if (std::abs(s.ball_direction) > 10)
          out.turn(s.ball_direction);  // kicks best ahead
      } else if (sure) {
        take_kick(s, m, out);
        m.set_kick_step = s.w.step();
      } else {
        go_to_ball(s, out, s.ball_distance > 3 ? 100 : 30);
      }
      return true;
    }
  }
  Spot spot =
      s.unum == s.f.goalkeeper ? s.f.home[static_cast<std::size_t>(s.unum)] : s.f.spot(s.unum, s.ball);
  if (!s.our(taker_side)) {  // keep away from their kick
    m.count(Duty::KeepAway);
    const double d = distance(spot, s.ball);
    if (d < kKeepAway) {
      const double dx = d > 0.1 ? (spot.x - s.ball.x) / d : -1, dy = d > 0.1 ? (spot.y - s.ball.y) / d : 0;
      spot = {s.ball.x + kKeepAway * dx, s.ball.y + kKeepAway * dy};
    }
  } else {
    m.count(Duty::Support);
  }
  hold(s, spot, out, 1.5);
  return true;
}

}  // namespace team
