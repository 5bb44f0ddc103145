#include "brain/decision_memo.hpp"

#include <bit>

namespace brain {
namespace {

bool same(const Percept& a, const Percept& b) {
  return a.ball_visible == b.ball_visible && a.goal_visible == b.goal_visible &&
         std::bit_cast<std::uint64_t>(a.ball_distance) == std::bit_cast<std::uint64_t>(b.ball_distance) &&
         std::bit_cast<std::uint64_t>(a.ball_direction) == std::bit_cast<std::uint64_t>(b.ball_direction) &&
         std::bit_cast<std::uint64_t>(a.goal_distance) == std::bit_cast<std::uint64_t>(b.goal_distance) &&
         std::bit_cast<std::uint64_t>(a.goal_direction) == std::bit_cast<std::uint64_t>(b.goal_direction);
}

std::uint64_t hash(const Percept& p) {
  std::uint64_t h =
      (p.ball_visible ? 0x9E3779B97F4A7C15ull : 0) ^ (p.goal_visible ? 0xC2B2AE3D27D4EB4Full : 0);
  for (const double v : {p.ball_distance, p.ball_direction, p.goal_distance, p.goal_direction}) {
    h ^= std::bit_cast<std::uint64_t>(v);
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
  }
  return h;
}

}  // namespace

DecisionMemo::DecisionMemo(int capacity_log2) : slots_(std::size_t{1} << capacity_log2) {}

void DecisionMemo::use(const Engine& engine) {
  engine_ = &engine;
  used_ = 0;
  if (++epoch_ == 0) {  // after 2^32 uses, clear for real
    for (Slot& s : slots_) s.epoch = 0;
    epoch_ = 1;
  }
}

Decision DecisionMemo::decide(const Percept& p) {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash(p) & mask;; i = (i + 1) & mask) {
    Slot& s = slots_[i];
    if (s.epoch != epoch_) {
      ++misses_;
      const Decision d = engine_->decide(p);
      if (used_ * 2 < slots_.size()) {
        s = {p, d, epoch_};
        ++used_;
      }
      return d;
    }
    if (same(s.key, p)) {
      ++hits_;
      return s.decision;
    }
  }
}

}  // namespace brain
