// Where to shoot: the point of the goal line between the posts that the opponents are furthest
// from reaching before the ball passes them. Shared by the Shoot skill (both worlds) and the
// team's planner, so that a rule set's shot and the team's are judged alike.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace skills {

struct Point {
  double x = 0, y = 0;  // metres (SimpleSoccer: cells), any frame the caller keeps to
};

// How a shot is judged: the ball leaves at `speed` and keeps `decay` of it each cycle; an
// opponent takes it within `reach`, having run `run(k)` in the k cycles the ball took to come
// nearest to it.
struct ShotModel {
  double speed = 2.5;
  double decay = 0.94;
  double reach = 1.2;
};

// The share of the half goal aimed across: nearer a post, the ball's noise and size miss it.
inline constexpr double kAimWidth = 0.8;

struct Aim {
  Point at;
  // Metres the nearest-to-reaching opponent would be short: positive is open; +infinity with no
  // opponent in the way.
  double margin = std::numeric_limits<double>::infinity();
};

// Of `aims` points on the line x = goal_x from -half_width to +half_width, the one with the
// greatest margin, tried from the middle outward so that among equals the middle wins (with no
// opponent seen, Shoot is KickTowardGoal).
template <typename Run>
Aim best_aim(Point ball, double goal_x, double half_width, int aims, std::span<const Point> opponents,
             const ShotModel& model, Run&& run) {
  const int side = std::max(aims / 2, 1);
  Aim best{{goal_x, 0}, -std::numeric_limits<double>::infinity()};
  for (int k = 0; k <= 2 * side; ++k) {
    const int i = (k % 2 == 0 ? 1 : -1) * ((k + 1) / 2);  // 0, -1, 1, -2, 2, ...
    const Point at{goal_x, half_width * i / side};
    const double len = std::max(std::hypot(at.x - ball.x, at.y - ball.y), 0.1);
    const double ux = (at.x - ball.x) / len, uy = (at.y - ball.y) / len;
    double margin = std::numeric_limits<double>::infinity();
    for (const Point& o : opponents) {
      const double along = std::clamp((o.x - ball.x) * ux + (o.y - ball.y) * uy, 0.0, len);
      const double aside = std::hypot(o.x - ball.x - along * ux, o.y - ball.y - along * uy);
      int cycles = 0;  // until the ball passes the opponent's nearest point of its way
      for (double rolled = 0, speed = model.speed; rolled < along && cycles < 50; ++cycles) {
        rolled += speed;
        speed *= model.decay;
      }
      margin = std::min(margin, aside - model.reach - run(cycles));
    }
    if (margin > best.margin) best = {at, margin};
  }
  return best;
}

}  // namespace skills
