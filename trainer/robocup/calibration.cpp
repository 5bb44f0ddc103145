#include "robocup/calibration.hpp"

#include <cmath>
#include <iterator>
#include <numbers>

#include "rcss/commands.hpp"

namespace robocup {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Cycles for the player's view to catch up with a placement: longer than the world model's
// ball memory (3 cycles) and than one see interval.
constexpr int kSettle = 8;

// Scripted cycles on one pitch, with the player and the ball placed by the trainer.
class Rig {
 public:
  Rig(Pitch& pitch, std::string team) : pitch_(pitch), team_(std::move(team)) {}

  const Truth& step(const std::vector<std::string>& commands = {}) { return last_ = pitch_.step(commands); }
  const Truth& settle(int cycles) {
    for (int i = 0; i < cycles; ++i) step();
    return last_;
  }
  // Play on, stamina full, everything at rest unless the ball is given a velocity.
  const Truth& place(double x, double y, double body, double ball_x, double ball_y, double ball_vx = 0,
                     double ball_vy = 0) {
    pitch_.trainer_command(rcss::change_mode_command("play_on"));
    pitch_.trainer_command(rcss::trainer_move_player(team_, 1, x, y, body));
    pitch_.trainer_command(rcss::trainer_move_ball(ball_x, ball_y, ball_vx, ball_vy));
    pitch_.trainer_command(rcss::recover_command());
    return step();
  }
  const Truth& last() const { return last_; }

 private:
  Pitch& pitch_;
  std::string team_;
  Truth last_;
};

double distance(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

// Whether the player perceives the ball at `r` metres and `angle` degrees from its body, with the
// player standing at (-20, 0) facing the opponents' goal.
bool ball_seen(Rig& rig, double r, double angle) {
  rig.place(-20, 0, 0, -20 + r * std::cos(angle * kDegToRad), r * std::sin(angle * kDegToRad));
  return rig.settle(kSettle).senses.percept.ball_visible;
}

// The server adds noise to every movement: each figure is the mean of kRepeats measurements.
constexpr int kRepeats = 4;

void measure_run(Rig& rig, Calibration& c) {
  for (const double power : kCalibrationPowers) {
    PowerReading d{power, 0, 0};
    for (int k = 0; k < kRepeats; ++k) {
      // One dash from rest, then the player glides to a stop.
      rig.place(-45, -20, 0, 45, 30);
      const double x0 = rig.settle(3).x, y0 = rig.last().y;
      rig.step({rcss::dash_command(power)});
      rig.settle(15);
      d.metres += distance(rig.last().x, rig.last().y, x0, y0) / kRepeats;
      // Dashing every cycle: the speed over cycles 10-70, past the acceleration.
      rig.place(-45, -20, 0, 45, 30);
      rig.settle(3);
      double x10 = 0;
      for (int i = 1; i <= 70; ++i) {
        rig.step({rcss::dash_command(power)});
        if (i == 10) x10 = rig.last().x;
      }
      d.speed += (rig.last().x - x10) / 60 / kRepeats;
    }
    c.dash.push_back(d);
    if (power == 100) c.run_speed = d.speed;
  }
}

// The ball straight ahead at `gap` metres: how far a kick of `power` sends it, its first step and
// the ratios of its steps (for the decay).
PowerReading kick_once(Rig& rig, double power, double gap, double& decay_sum, int& decay_n) {
  rig.place(-30, 0, 0, -30 + gap, 0);
  const Truth& before = rig.settle(2);
  const double bx = before.ball_x, by = before.ball_y;
  PowerReading k{power, 0, 0};
  double px = bx, py = by, last_step = 0;
  for (int i = 0; i < 80; ++i) {  // the kick's own cycle moves the ball its first step
    const Truth& t = i == 0 ? rig.step({rcss::kick_command(power, 0)}) : rig.step();
    const double s = distance(t.ball_x, t.ball_y, px, py);
    if (i == 0) k.speed = s;
    if (last_step > 0.5 && s > 0) {  // ratios of large steps: the server rounds positions
      decay_sum += s / last_step;
      ++decay_n;
    }
    last_step = s;
    px = t.ball_x;
    py = t.ball_y;
    if (i > 0 && s < 0.005) break;
  }
  k.metres = distance(px, py, bx, by);
  return k;
}

void measure_kick(Rig& rig, Calibration& c) {
  double decay_sum = 0;
  int decay_n = 0;
  // The kickable distance first: the farthest ball straight ahead that a full kick moves.
  for (double gap = 0.45; gap <= 1.6; gap += 0.025) {
    rig.place(-30, 0, 0, -30 + gap, 0);
    const double bx = rig.settle(2).ball_x;
    rig.step({rcss::kick_command(100, 0)});
    if (rig.step().ball_x - bx > 0.5) c.kickable_distance = gap;
  }
  // A kick's effect falls with the ball's distance: average over the kickable range.
  const double gaps[] = {0.5, 0.5 + (c.kickable_distance - 0.5) / 2, c.kickable_distance};
  for (const double power : kCalibrationPowers) {
    PowerReading mean{power, 0, 0};
    for (int r = 0; r < kRepeats; ++r)
      for (const double gap : gaps) {
        const PowerReading k = kick_once(rig, power, gap, decay_sum, decay_n);
        mean.metres += k.metres / (std::size(gaps) * kRepeats);
        mean.speed += k.speed / (std::size(gaps) * kRepeats);
      }
    c.kick.push_back(mean);
  }
  c.ball_decay = decay_n > 0 ? decay_sum / decay_n : 0;
}

void measure_view(Rig& rig, Calibration& c) {
  for (double a = 0; a <= 90; a += 2.5)
    if (ball_seen(rig, 10, a) && ball_seen(rig, 10, -a)) c.view_half_angle = a;
  for (const double r : {10.0, 20.0, 40.0, 60.0, 80.0, 100.0}) {
    rig.place(-50, 0, 0, -50 + r, 0);
    if (rig.settle(kSettle).senses.percept.ball_visible) c.view_range = r;
  }
  c.view_unlimited = c.view_range >= 100;
  for (double r = 0.5; r <= 6; r += 0.25)
    if (ball_seen(rig, r, 180)) c.close_distance = r;
}

void measure_turn(Rig& rig, Calibration& c) {
  constexpr int kTurns = 2 * kRepeats;
  for (int i = 0; i < kTurns; ++i) {
    rig.place(-40, 0, 0, 40, 30);
    const double body0 = rig.settle(3).body;
    c.turn_at_rest += (rig.step({rcss::turn_command(90)}).body - body0) / kTurns;
    rig.place(-40, 0, 0, 40, 30);
    rig.settle(3);
    for (int d = 0; d < 20; ++d) rig.step({rcss::dash_command(100)});
    const double body1 = rig.last().body;
    c.turn_running += (rig.step({rcss::turn_command(180)}).body - body1) / kTurns;
  }
}

// Shots rolled at the goal line at growing offsets: the goal mouth's effective half-width
// (the posts' and the ball's sizes included).
void measure_goal(Rig& rig, Calibration& c) {
  for (double y = 5; y <= 9; y += 0.125) {
    rig.place(-40, 0, 0, 49, y, 2.0, 0);
    for (int i = 0; i < 15; ++i) {
      const Truth& t = rig.step();
      if (t.goal) c.goal_width = 2 * y;
      if (t.goal || t.play_stopped) break;
    }
  }
}

}  // namespace

Calibration calibrate(const PitchSettings& settings, const std::atomic<bool>& stop,
                      const std::function<void(std::string_view name)>& measured) {
  Pitch pitch(settings, stop);
  Rig rig(pitch, settings.player.team);
  Calibration c;
  const auto step = [&](void (*measure)(Rig&, Calibration&), std::string_view name) {
    measure(rig, c);
    if (measured) measured(name);
  };
  step(measure_run, "run");
  step(measure_kick, "kick");
  step(measure_view, "view");
  step(measure_turn, "turn");
  step(measure_goal, "goal");
  c.cycles = pitch.cycles();
  return c;
}

}  // namespace robocup
