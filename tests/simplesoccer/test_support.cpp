#include "support.hpp"

namespace ss = simplesoccer;

namespace sstest {

ss::Config quiet_config() {
  ss::Config cfg = ss::default_config();
  cfg.ball_start = ss::BallStart::CentreSpot;
  cfg.inactivity_ticks = 0;
  cfg.goal_target = 0;
  return cfg;
}

ss::Game one_player(const ss::Config& cfg, ss::Cell player, double facing, ss::Cell ball) {
  ss::Game game(cfg, 1, 0, 7);
  game.place_player(0, player, facing);
  game.place_ball(ball);
  return game;
}

void run(ss::Game& game, int n) {
  for (int i = 0; i < n; ++i) game.tick();
}

}  // namespace sstest
