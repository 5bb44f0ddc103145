#include "simplesoccer/scripted.hpp"

namespace simplesoccer {

BallChasers::BallChasers(const Game& game) {
  for (int p = 0; p < game.player_count(); ++p) chasers_.emplace_back(game.config(), game.team(p));
}

void BallChasers::command(Game& game) {
  for (int p = 0; p < game.player_count(); ++p) game.command(p, chasers_[p].decide(game.view(p)));
}

}  // namespace simplesoccer
