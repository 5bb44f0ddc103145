// One episode of the task against a goalkeeper and defenders (evaluation/opposition.hpp) in
// SimpleSoccer: our player is West player 0, the goalkeeper East player 1 and the defenders East
// players 2, 3, ..., played by simplesoccer/opponents.hpp's controllers. The start is the one
// rcssserver's pitch makes from the same seed, mapped onto the grid; the episode ends as there.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "evaluation/fitness.hpp"
#include "evaluation/opposition.hpp"
#include "simplesoccer/game.hpp"
#include "simplesoccer/opponents.hpp"
#include "simplesoccer/replay.hpp"
#include "skills/player.hpp"

namespace evaluation {

struct OpposedOutcome {
  GameOutcome game;  // distances in cells
  EpisodeEnd end = EpisodeEnd::TimeUp;
};

// A controller key drawn afresh for each episode, uniformly from [low, high] (whole numbers for a
// whole key): the controllers are only fitted to helios-base's players, so rules evolved against
// a spread of them cannot lean on one fit's faults.
struct ControllerRange {
  std::string key;
  double low = 0, high = 0;
  bool whole = false;
  friend bool operator==(const ControllerRange&, const ControllerRange&) = default;
};
// `params` with each ranged key drawn for episode `seed`, in the order given (the experiment
// keeps them in the keys' order, so that a resumed run draws the same).
simplesoccer::OpponentParams episode_controllers(const simplesoccer::OpponentParams& params,
                                                 std::span<const ControllerRange> ranges, std::uint64_t seed);

// `game` must hold one West player and task.count() East players.
OpposedOutcome play_opposed(simplesoccer::Game& game, skills::Player& player, std::uint64_t seed,
                            const Opposition& task, const simplesoccer::OpponentParams& params,
                            simplesoccer::Replay* replay = nullptr);

// The start of episode `seed`: the game reset and its players and ball placed.
void start_opposed(simplesoccer::Game& game, std::uint64_t seed, const Opposition& task);

// Where a point of rcssserver's field (metres, 105 x 68) lies on `config`'s grid.
simplesoccer::Cell grid_cell(const simplesoccer::Config& config, double x, double y);

}  // namespace evaluation
