#include "team/support.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "team/planner.hpp"

namespace team {
namespace {
constexpr std::array<double, 2> kRings = {3, 6};  // metres from its place a player tries
constexpr double kRingWay = 45;                   // degrees between the spots on a ring
constexpr std::array<double, 4> kSpeeds = {2.8, 2.4, 2.0,
                                           1.6};  // the planner's through-pass speeds, fastest first
constexpr double kClearEnough = 1;                // metres of margin: a lane this clear is open
constexpr double kStops = 0.2;                    // metres a cycle: a ball this slow has stopped short

// Where our quickest player meets the ball: where it rolls in our_reach cycles.
Spot meeting(const Situation& s) {
  const double roll = (1 - std::pow(s.decay, s.our_reach)) / (1 - s.decay);
  return {s.ball.x + s.ball_v.x * roll, s.ball.y + s.ball_v.y * roll};
}
}  // namespace

double lane_margin(const Situation& s, const std::vector<Threat>& them, Spot from, Spot to, int delay,
                   double floor) {
  const double d = distance(from, to);
  if (meets_in_time(s, to, from, 2)) return std::max(floor, s.pass_margin(them, from, delay + 1));
  const double ux = (to.x - from.x) / d, uy = (to.y - from.y) / d;
  double best = floor;
  for (const double speed : kSpeeds) {
    double roll = 0, step = speed, least = 1e9;
    for (int c = 1; c <= Situation::kHorizon && least > best; ++c) {
      roll = std::min(d, roll + step);
      step *= s.decay;
      const Spot p{from.x + roll * ux, from.y + roll * uy};
      least = std::min(least, s.pass_margin(them, p, c + delay));
      if (meets_in_time(s, to, p, c)) break;
      if (step < kStops) least = floor;
    }
    best = std::max(best, least);
  }
  return best;
}

// A spot counts as clear once its margin reaches kClearEnough, so that of the clear spots the
// one nearest its place wins and the shape holds where it can: the rings are tried from the
// inside out, and the search stops at the first that has a clear spot.
Spot support_spot(const Situation& s, Spot place, std::optional<double> most_x) {
  const Spot from = meeting(s);
  if (distance(from, place) > kPassMax + kRings.back()) return place;
  const std::vector<Threat> them = s.threats(true);
  Spot best = place;
  double best_margin = -1e9;
  const auto consider = [&](Spot p) {
    if (std::abs(p.x) > rcss::kPitchHalfLength - 2 || std::abs(p.y) > rcss::kPitchHalfWidth - 2) return;
    if (in_our_area(p) || (most_x && p.x > *most_x)) return;
    if (const double r = distance(from, p); r < kPassMin || r > kPassMax) return;
    if (const double margin = std::min(kClearEnough, lane_margin(s, them, from, p, s.our_reach, best_margin));
        margin > best_margin) {
      best = p;
      best_margin = margin;
    }
  };
  consider(place);
  for (const double r : kRings)
    for (double a = 0; a < 360 && best_margin < kClearEnough; a += kRingWay)
      consider({place.x + r * std::cos(a * kDeg), place.y + r * std::sin(a * kDeg)});
  return best;
}

}  // namespace team
