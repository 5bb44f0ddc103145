#include "evaluation/early_end.hpp"

#include <bit>

namespace evaluation {

EarlyEnd::EarlyEnd(const simplesoccer::Config& config)
    : tick_limit_(config.tick_limit), inactivity_ticks_(config.inactivity_ticks) {
  active_.reserve(static_cast<std::size_t>(config.tick_limit));
}

void EarlyEnd::start() {
  forget();
  kicks_ = goals_ = -1;
}

void EarlyEnd::forget() {
  if (++epoch_ == 0) {  // after 2^32 clears, clear for real
    slots_.fill({});
    epoch_ = 1;
  }
  used_ = 0;
  active_.clear();
}

bool EarlyEnd::repeats(const simplesoccer::Game& game, const skills::Player& player) {
  const simplesoccer::Stats& st = game.stats();
  const int kicks = st.kicks[0] + st.kicks[1], goals = st.goals[0] + st.goals[1];
  if (kicks != kicks_ || goals != goals_ || player.draws() != draws_) {
    forget();  // the state moved on for good: earlier points can never come back
    kicks_ = kicks;
    goals_ = goals;
    draws_ = player.draws();
  }
  if (game.player_count() != 1 || !game.at_rest() || !player.settled() || used_ * 2 >= kSlots) return false;
  // A player that has just run turns less (turn_limit_running): not the same point as standing.
  if (game.config().turn_limit_running < 180.0 && game.ran(0)) return false;
  const std::uint64_t facing = std::bit_cast<std::uint64_t>(game.facing(0));
  const std::uint64_t stride = std::bit_cast<std::uint64_t>(game.stride(0));
  const simplesoccer::Cell cell = game.player_cell(0);
  const std::uint64_t hash =
      (facing ^ (facing >> 29) ^ stride ^ static_cast<std::uint64_t>(cell.x) * 0x9E3779B97F4A7C15ull ^
       static_cast<std::uint64_t>(cell.y) * 0xC2B2AE3D27D4EB4Full) *
      0xFF51AFD7ED558CCDull;
  for (std::size_t i = (hash >> 40) % kSlots;; i = (i + 1) % kSlots) {
    Slot& s = slots_[i];
    if (s.epoch != epoch_) {  // empty: remember this point
      s = {facing, stride, cell, epoch_, static_cast<int>(active_.size())};
      ++used_;
      return false;
    }
    if (s.facing == facing && s.stride == stride && s.cell == cell) {
      final_ticks_ = ticks_to_end(game, static_cast<std::size_t>(s.tick));
      ++ended_;
      return true;
    }
  }
}

// The ticks the game ends with when it repeats active_[from..] for ever from now on.
int EarlyEnd::ticks_to_end(const simplesoccer::Game& game, std::size_t from) const {
  int ticks = game.tick_count(), idle = game.idle_ticks();
  for (std::size_t k = from;; k = k + 1 < active_.size() ? k + 1 : from) {
    ++ticks;
    idle = active_[k] ? 0 : idle + 1;
    if ((inactivity_ticks_ > 0 && idle >= inactivity_ticks_) || ticks >= tick_limit_) return ticks;
  }
}

}  // namespace evaluation
