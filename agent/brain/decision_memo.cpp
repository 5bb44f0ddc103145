#include "brain/decision_memo.hpp"

#include <bit>

namespace brain {
namespace {

bool same(const Percept& a, const Percept& b) {
  const auto eq = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  return a.ball_visible == b.ball_visible && a.goal_visible == b.goal_visible &&
         a.opponent_visible == b.opponent_visible && eq(a.ball_distance, b.ball_distance) &&
         eq(a.ball_direction, b.ball_direction) && eq(a.goal_distance, b.goal_distance) &&
         eq(a.goal_direction, b.goal_direction) && eq(a.opponent_distance, b.opponent_distance) &&
         eq(a.opponent_direction, b.opponent_direction);
}

std::uint64_t hash(const Percept& p) {
  std::uint64_t h = (p.ball_visible ? 0x9E3779B97F4A7C15ull : 0) ^
                    (p.goal_visible ? 0xC2B2AE3D27D4EB4Full : 0) ^
                    (p.opponent_visible ? 0x165667B19E3779F9ull : 0);
  for (const double v : {p.ball_distance, p.ball_direction, p.goal_distance, p.goal_direction,
                         p.opponent_distance, p.opponent_direction}) {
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
