#include "evaluation/opposition.hpp"

#include <algorithm>

#include "ga/random.hpp"

namespace evaluation {

Placement start_placement(std::uint64_t seed, const StartRegion& region, int opponents) {
  ga::Rng rng(ga::mix_seed(seed, 0x706c616365));  // "place"
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * ga::uniform01(rng); };
  Placement p;
  p.x = between(region.x_min, region.x_max);
  p.y = between(region.y_min, region.y_max);
  switch (region.ball) {
    case StartRegion::Ball::Centre: break;
    case StartRegion::Ball::AtFeet:
      p.ball_x = p.x + 0.6;  // kickable at once (1.085 m for rcssserver's default type), facing the goal
      p.ball_y = p.y;
      break;
    case StartRegion::Ball::Loose:
      p.ball_x = between(region.x_min, region.x_max);
      p.ball_y = between(region.y_min, region.y_max);
      break;
  }
  for (int k = 0; k < opponents; ++k) {
    if (k == 0) {
      p.opponents.emplace_back(between(50.5, 51.5), between(-4, 4));
      continue;
    }
    const double from = std::min(p.ball_x + 5, 46.0);
    p.opponents.emplace_back(between(from, 47), between(-15, 15));
  }
  return p;
}

}  // namespace evaluation
