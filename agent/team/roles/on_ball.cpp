#include <optional>

#include "team/planner.hpp"
#include "team/roles/roles.hpp"

namespace team {
namespace {
constexpr double kPressed = 5;  // metres: an opponent this near the ball presses its holder

// With nothing on, the ball is kept rather than handed to the rule set, whose kick ahead went
// to the other side nine times in ten: a ball still within reach next cycle lets the body turn
// upfield, where dribbles open; else a hold moves it where no opponent gets to it next.
bool keep(const Situation& s, Memory& m, rcss::Commands& out) {
  const double upfield = s.direction_to({s.me.x + 10, s.me.y});
  const Spot ball_next{s.ball.x + s.ball_v.x, s.ball.y + s.ball_v.y};
  if (std::abs(upfield) > kRunAngle && distance(next_place(s), ball_next) < s.w.kickable_area() - kSureKick) {
    out.turn(upfield);
    return true;
  }
  if (const std::optional<BallMove> hold = plan(s, {.holds = true})) {
    play(s, m, *hold, out);
    return true;
  }
  return false;
}

}  // namespace

// Near our goal a ball at the feet is passed, dribbled out or cleared (helios-base took four of
// five clearances: docs/results/ball-losses.md), near theirs it is shot; a pressed
// player passes, dribbles or holds the ball, whichever the planner values more (the rule set
// would dribble into them); short of their final third the ball is passed or dribbled where no
// opponent gets to it first, whichever gains more. With none of these on, it is kept, else
// cleared. In their final third the ball is the rule set's; a rule set that shoots was evolved
// to beat a goalkeeper and defenders from there (trainer/configs/opponents/) and shoots for
// itself.
bool on_ball(const Situation& s, Memory& m, rcss::Commands& out, bool rules_shoot) {
  m.count(Duty::Chaser);
  if (s.kickable) {
    if (rules_shoot && s.ball.x > kFinalThird) return false;
    const bool pressed = s.opponent_near(s.ball, kPressed);
    if (shot_on(s)) {
      take_kick(s, m, out);
      return true;
    }
    if (s.ball.x < kPressLine) {  // a dribble or a hold keeps the ball a clearance mostly loses
      if (const std::optional<BallMove> move =
              plan(s, {.passes = true, .dribbles = true, .holds = !in_our_area(s.ball), .clears = true}))
        play(s, m, *move, out);
      return true;
    }
    if (pressed || s.ball.x < kFinalThird) {
      if (const std::optional<BallMove> move =
              plan(s, {.passes = true, .dribbles = true, .holds = pressed})) {
        play(s, m, *move, out);
        return true;
      }
      if (keep(s, m, out)) return true;
      // with nothing safe, a checked clearance: the rule set's kicks here went to the other
      // side 24 times in 25 (docs/results/pressure.md)
      if (s.ball.x < kFinalThird)
        if (const std::optional<BallMove> clear = plan(s, {.clears = true})) {
          play(s, m, *clear, out);
          return true;
        }
    }
  } else if (s.w.step() <= m.dribble_until) {  // after its dribbled ball
    go_to_ball(s, out, 100);
    return true;
  }
  // an opponent dribbling in our half is met goal side, not chased: running at a dribbled ball
  // ends level with it, where it can be neither kicked nor tackled
  if (!s.kickable && s.ball.x < 0 && s.opponent_near(s.ball, kHeld)) return cover(s, m, out, 0);
  return false;
}

bool receive(const Situation& s, Memory& m, rcss::Commands& out) {
  m.count(Duty::Receiver);
  // a pass is met at full speed: the half's stamina budget would slow a receiver far from the ball
  if (s.w.stamina() >= kStaminaReserve) out.limit_dash(100);
  // the pass's ball rolls on in the world model as said or seen since: it is met on its way,
  // seen or not, and the receive point is run to only when it cannot be reached in time (to
  // switch between the two as sees come and go turned the receiver about, twice when moving)
  if (s.intercept(s.w.kickable_area() - kSureKick).cycles < Situation::kHorizon)
    go_to_ball(s, out, 100);
  else
    run(s.direction_to(*s.pass_to_me), 100, out);
  return true;
}

}  // namespace team
