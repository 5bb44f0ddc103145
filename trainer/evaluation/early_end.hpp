// Exact early ends of SimpleSoccer games with one player alone on the field (thesis 4.6.1).
//
// Call a point between ticks settled when the ball and the player stand still and the player
// has nothing queued, no GoToBall run and no hunt run. The game's whole future from a settled
// point is fixed by the player's cell, facing and stride (the progress of slow dashes toward the
// next cell, when speeds follow power), the ball's cell and the random numbers drawn
// so far: the simulator and the skills are deterministic, the rule set is a pure function of
// the percept, and the views follow from the positions (an unseen object's last distance and
// direction, which a view keeps, are read neither by the rules nor by the skills). So when the game comes
// back to a settled point with the same cell and facing, no kick, goal or random draw having happened since,
// it repeats that stretch, tick for tick, until it ends: no goal or kick can come, the ball never moves
// again, and the ticks it still lasts follow from the stretch's pattern of active and idle ticks under the
// inactivity and tick limits. Such a game is ended there with exactly the outcome of playing it out. (A
// player standing still is a stretch of one tick.)
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "simplesoccer/game.hpp"
#include "skills/player.hpp"

namespace evaluation {

class EarlyEnd {
 public:
  explicit EarlyEnd(const simplesoccer::Config& config);
  void start();  // a new game
  // Before the player acts. True when the game repeats from here to its end; final_ticks() then
  // gives the tick count it ends with.
  bool repeats(const simplesoccer::Game& game, const skills::Player& player);
  // After every tick.
  void after_tick(const simplesoccer::Game& game) { active_.push_back(game.acted_last_tick() ? 1 : 0); }
  int final_ticks() const { return final_ticks_; }
  long long ended() const { return ended_; }  // games ended early so far (for tests and benchmarks)

 private:
  static constexpr std::size_t kSlots = 4096;  // settled points remembered, at most half full
  struct Slot {
    std::uint64_t facing = 0;  // its bits: only the same number is the same point
    std::uint64_t stride = 0;  // the player's progress toward its next cell, its bits
    simplesoccer::Cell cell;
    std::uint32_t epoch = 0;
    int tick = 0;  // index into active_
  };
  void forget();
  int ticks_to_end(const simplesoccer::Game& game, std::size_t from) const;

  int tick_limit_, inactivity_ticks_;
  std::array<Slot, kSlots> slots_{};
  std::uint32_t epoch_ = 0;  // slots of other epochs are empty
  std::size_t used_ = 0;
  std::vector<std::uint8_t> active_;  // since the last kick, goal or draw: did the tick act?
  int kicks_ = -1, goals_ = -1;
  std::uint64_t draws_ = 0;
  int final_ticks_ = 0;
  long long ended_ = 0;
};

}  // namespace evaluation
