#include "team/tactics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "rcss/say.hpp"
#include "team/planner.hpp"
#include "team/roles/roles.hpp"
#include "team/set_plays.hpp"

namespace team {
namespace {
using rcss::PlayMode;
constexpr int kFaultGuard = 10;       // cycles a set play's taker leaves the ball alone after its kick
constexpr double kTackleFails = 0.3;  // tackle only when it fails this rarely
constexpr double kMaxNeck = 90;       // rcssserver's maxneckang (and -minneckang)
constexpr double kCloseView = 8;      // metres from the ball: a narrow view nearer
constexpr double kWideView = 25;      // metres from the ball: a wider view beyond
// metres: a ball this near next cycle is shown whatever the head faces (visible_distance 3, less
// the noise and a cycle of this player's run)
constexpr double kFelt = 2.2;
constexpr double kDashReach = 0.6;  // metres: a full-power dash from rest
constexpr int kStale = 20;          // cycles: a direction unseen this long is as unknown as one never seen

// The head direction (global, within the neck's reach of a body facing `body`) whose view cone
// of `angle` degrees covers what this player has looked at least lately, upfield on a tie.
double scan_direction(const Situation& s, double body, double angle) {
  const double upfield = s.s > 0 ? 0 : 180;
  double best = body, most = -1;
  for (double head = body - kMaxNeck; head <= body + kMaxNeck; head += 10) {
    double stale = 0;
    for (double d = head - angle / 2 + 5; d < head + angle / 2; d += 10) {
      const int seen = s.w.looked_at(d);
      stale += seen < 0 ? kStale : std::min(kStale, s.w.step() - seen);
    }
    stale -= 1e-3 * std::abs(rcss::normalize_deg(head - upfield));
    if (stale > most) {
      most = stale;
      best = head;
    }
  }
  return best;
}
}  // namespace

const Situation& Tactics::now(const rcss::WorldModel& w) {
  if (!now_ || now_step_ != w.step() || now_world_ != &w) {
    now_.emplace(w, *f_);
    now_step_ = w.step();
    now_world_ = &w;
  }
  return *now_;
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
  now_.reset();  // take starts every cycle: what the last one saw is gone
  const Situation& s = now(w);
  out.limit_dash(dash_limit(s));
  if (m_.catch_ban > 0) --m_.catch_ban;
  if (w.play_mode().text != m_.mode) {
    m_.mode.assign(w.play_mode().text);
    m_.mode_start = w.time();
  }
  const PlayMode mode = w.play_mode().mode;
  if (mode == PlayMode::BeforeKickOff || mode == PlayMode::Goal) {  // placed already: face the centre
    m_.count(Duty::Setup);
    face_centre(s, out);
    return true;
  }
  if (w.frozen() > 0) {  // rcssserver drops body commands till the freeze ends
    m_.count(Duty::Frozen);
    return true;
  }
  if (!s.ball_known) {
    m_.count(Duty::Search);
    out.turn(60);
    return true;
  }
  if (mode != PlayMode::PlayOn) return set_play(s, m_, out);
  return play_on(s, out);
}

bool Tactics::play_on(const Situation& s, rcss::Commands& out) {
  if (s.unum == f_->goalkeeper) return keeper(s, m_, out, keeper_rules_);
  // the taker of a set play may not play the ball again before another player has (the referee
  // gives the opponents a free kick): a kick-off passed back rolls past its taker
  const bool barred = s.w.step() - m_.set_kick_step <= kFaultGuard;
  // two kicks in one cycle add up and send the ball neither's way (3% of our kicks in play,
  // docs/results/passes.md): the other steps off toward its place
  if (s.kickable && s.mate_kicks_first()) {
    m_.count(Duty::Support);
    hold(s, f_->place(s.unum, s.ball, s.ours()), out, 1.5);
    return true;
  }
  if (!barred && tackle(s, m_, out, kTackleFails)) return true;
  if (s.pass_to_me && !s.kickable && !s.opponent_near(s.ball, kHeld)) return receive(s, m_, out);
  if (!barred && s.ball_rank == 0) return on_ball(s, m_, out, rules_shoot_);
  switch (f_->role(s.unum)) {
    case Role::Forward: return forward(s, m_, out, barred);
    case Role::Goalkeeper:  // a goalkeeper's number that joined as a field player
    case Role::Defender:
    case Role::Midfielder: return back(s, m_, out, barred);
  }
  return back(s, m_, out, barred);
}

// Keep the ball in view: the head turns toward it (where this cycle's turn leaves the body),
// within the neck's range. A player that has lost it looks straight ahead while its body
// turns round to find it (a sweeping head could keep step with the turns and never face it).
void Tactics::look(const rcss::WorldModel& w, rcss::Commands& out) {
  const Situation& s = now(w);
  if (!w.pose().valid) return;
  double target = s.ball_known ? s.ball_direction - out.body_turn() : 0;
  // Near the ball, which every see shows when this near, the head scans for the opponents a
  // pass or dribble must beat: most that took our passes had not been in the passer's view
  // (docs/results/passes.md). The cycle before a kick it looks at the ball again: only inside
  // the cone does the server show how the ball rolls.
  const double next = distance(next_place(s), {s.ball.x + s.ball_v.x, s.ball.y + s.ball_v.y});
  if (s.ball_known && !out.kick() && next < kFelt && next > s.w.kickable_area() + kDashReach) {
    const double body = w.pose().body + out.body_turn();
    const double narrow = w.view_angle("narrow");
    target = rcss::normalize_deg(scan_direction(s, body, narrow) - body);
  }
  const double moment = std::clamp(target, -kMaxNeck, kMaxNeck) - w.pose().neck;
  if (std::abs(moment) > 1) out.turn_neck(moment);
  // Far from the ball a wide view (180 degrees, a see every third cycle in synch see) shows the
  // players to mark and pass to; nearer, the normal one (120 degrees, every second) follows the
  // ball closer; close to it the narrow one (60 degrees, every cycle) sees a dribbled ball every
  // time it moves. Between the distances the view stays as it is.
  const char* want = !s.ball_known                                                         ? "normal"
                     : s.ball_distance < kCloseView + (w.view_width() == "narrow" ? 2 : 0) ? "narrow"
                     : s.ball_distance > kWideView                                         ? "wide"
                     : s.ball_distance < kWideView - 5 || w.view_width() == "narrow"       ? "normal"
                                                                                           : nullptr;
  if (want && w.view_width() != want) out.change_view(want);
  // The teammate nearest the ball tells the others where it is and how it rolls, when it sees
  // it this cycle and does not kick it (a kick changes the roll): librcsc's ball part, which
  // helios-base players understand too. A passer says its pass instead: the receiver, the
  // receive point, and the ball as kicked.
  const Memory::PassPlayed& p = m_.pass;
  if (p.step == w.step() && out.kick()) {
    if (const auto part = rcss::say::pass_part(
            {p.receiver, {p.at.x, p.at.y}, {{p.ball.x, p.ball.y}, {p.velocity.x, p.velocity.y}}},
            w.ball_speed_max()))
      out.say(*part);
  } else if (w.ball_age() == 0 && w.ball().heard_from == 0 && w.ball().global && !out.kick() &&
             s.ball_rank == 0) {
    // with our offside line, where it saw it (librcsc says it only from x = 10 on)
    std::string said =
        rcss::say::ball_part({{s.ball.x, s.ball.y}, {s.ball_v.x, s.ball_v.y}}, w.ball_speed_max());
    if (s.seen_line)
      if (const auto line = rcss::say::offside_line_part(s.offside_line)) said += *line;
    out.say(said);
  }
  // Of the teammates, one is heard a cycle: the one nearest the ball, who says where it is.
  if (s.nearest_mate != 0 && s.nearest_mate != m_.attention) {
    out.attend(s.nearest_mate);
    m_.attention = s.nearest_mate;
  }
}

void Tactics::idle(const rcss::WorldModel& w, rcss::Commands& out) {
  const Situation& s = now(w);
  if (!s.ball_known) {
    out.turn(60);
  } else if (s.kickable) {
    take_kick(s, m_, out);
  } else {
    go_to_ball(s, out, 100);
  }
}

}  // namespace team
