// A memo of one engine's decisions by percept. Percepts come from quantised positions (cell or
// flag distances, a few facings), so a rule set meets the same ones again and again, and a
// lookup costs less than an inference. Keys are compared field by field, exactly, so a hit
// returns what decide() returns. Fixed capacity, no allocation after construction; once half
// full it stops remembering new percepts.
#pragma once

#include <cstdint>
#include <vector>

#include "brain/engine.hpp"

namespace brain {

class DecisionMemo {
 public:
  DecisionMemo() : DecisionMemo(10) {}
  explicit DecisionMemo(int capacity_log2);
  // Forgets everything, and decides with `engine` (which must outlive its use) from now on.
  void use(const Engine& engine);
  Decision decide(const Percept& p);
  long long hits() const { return hits_; }
  long long misses() const { return misses_; }

 private:
  struct Slot {
    Percept key;
    Decision decision;
    std::uint32_t epoch = 0;
  };
  const Engine* engine_ = nullptr;
  std::vector<Slot> slots_;
  std::uint32_t epoch_ = 0;  // slots of other epochs are empty
  std::size_t used_ = 0;
  long long hits_ = 0, misses_ = 0;
};

}  // namespace brain
