#pragma once
// Shared helpers for the SimpleSoccer tests.
#include <string>

#include "simplesoccer/game.hpp"

namespace sstest {

// The shipped defaults with the ball at the centre spot and no early game end, so scenarios are
// set up explicitly by place_player / place_ball.
simplesoccer::Config quiet_config();

// A one-player (West) game with the player and ball placed as given.
simplesoccer::Game one_player(const simplesoccer::Config& cfg, simplesoccer::Cell player, double facing,
                              simplesoccer::Cell ball);

// Ticks `n` times without new commands.
void run(simplesoccer::Game& game, int n);

}  // namespace sstest
