#pragma once
// A hand-written controller for demos, tests and benchmarks (not part of the evolved players):
// turn to the ball, run to it, turn toward the attacked goal, kick. It only ever dashes and kicks
// straight ahead, so it behaves the same in RoboCup-emulation and native modes. It remembers where
// it last saw the ball, because at the diamond's wide corners turning toward the ball can lose it.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "simplesoccer/game.hpp"

namespace simplesoccer {

class BallChaser {
 public:
  BallChaser(const Config& config, Side team, double dash_power = 40.0, double kick_power = 60.0)
      : goal_(config.goal_cell(opponent(team))),
        patrol_{Cell{config.centre_x(), config.width / 4},
                Cell{config.centre_x(), config.width - 1 - config.width / 4}},
        dash_power_(dash_power),
        kick_power_(kick_power) {}

  // The player knows its own cell and the field, so it can aim at a goal it cannot see.
  Command decide(const View& v) {
    if (v.ball.visible) {
      last_ball_ = v.ball.cell;
      memory_ = kMemoryTicks;
    }
    const bool remembered = memory_ > 0;
    memory_ = v.self == last_ball_ ? 0 : std::max(memory_ - 1, 0);
    if (v.ball_kickable) {  // aim along the ball's own path to the goal
      const Cell ball = remembered ? last_ball_ : v.self;
      const double to_goal = normalize_degrees(direction_to(ball, goal_) - v.facing);
      return std::abs(to_goal) <= 15.0 ? Command::kick(0.0, kick_power_) : Command::turn(to_goal);
    }
    if (v.ball.visible) return toward(v.ball.direction);
    if (remembered) return toward(relative(v, last_ball_));
    // Hunt: the ball is put on the centre line, so patrol it between its quarter points.
    if (distance(v.self, patrol_[leg_]) <= 1.5) leg_ = 1 - leg_;
    return toward(relative(v, patrol_[leg_]));
  }

 private:
  static double relative(const View& v, Cell target) {
    return normalize_degrees(direction_to(v.self, target) - v.facing);
  }
  Command toward(double dir) const {
    return std::abs(dir) > 20.0 ? Command::turn(dir) : Command::dash(0.0, dash_power_);
  }

  Cell goal_;
  std::array<Cell, 2> patrol_;
  int leg_ = 0;
  // A memory that fades, so players blocked on the way to a stale cell go back to hunting.
  static constexpr int kMemoryTicks = 10;
  Cell last_ball_;
  int memory_ = 0;
  double dash_power_;
  double kick_power_;
};

// One BallChaser per player of a game.
class BallChasers {
 public:
  explicit BallChasers(const Game& game);
  void command(Game& game);  // gives every player its decision for the coming tick

 private:
  std::vector<BallChaser> chasers_;
};

}  // namespace simplesoccer
