// decide() runs every tick of every evaluation: it must not touch the heap.
#include <gtest/gtest.h>

#include "brain/engine.hpp"
#include "ga/chromosome.hpp"
#include "support/allocation_counter.hpp"

namespace {

using namespace brain;

TEST(Allocation, DecideDoesNotAllocate) {
  for (Mode mode : {Mode::Emulation, Mode::Native}) {
    for (Defuzzifier defuzzifier : {Defuzzifier::MeanOfMaximum, Defuzzifier::FuzzyliteMeanOfMaximum}) {
      const ga::Alphabet alphabet(SkillSet::full(mode));
      ga::Rng rng(11);
      EngineOptions options;
      options.mode = mode;
      options.defuzzifier = defuzzifier;
      for (int i = 0; i < 50; ++i) {
        const Engine engine(ga::decode(ga::random_chromosome(rng, alphabet, 64)),
                            default_membership(Environment::SimpleSoccer), options);
        Percept p;
        p.ball_visible = i % 3 != 0;
        p.ball_distance = i % 20;
        p.ball_direction = 7.0 * i - 170;
        p.goal_visible = i % 2 == 0;
        p.goal_distance = 3.0 * i;
        p.goal_direction = 170 - 5.0 * i;
        const long before = test_support::allocations();
        const Decision d = engine.decide(p);
        EXPECT_EQ(test_support::allocations(), before);
        volatile double sink = d.output.power;
        (void)sink;
      }
    }
  }
}

}  // namespace
