// The decision memo answers as the engine does: percepts that differ in any one field, by as
// little as one bit, are different keys; a full memo goes on answering by inference.
#include <gtest/gtest.h>

#include <cmath>

#include "brain/decision_memo.hpp"
#include "ga/chromosome.hpp"

namespace {

using namespace brain;

void expect_same(const Decision& a, const Decision& b) {
  EXPECT_EQ(a.fired, b.fired);
  EXPECT_EQ(a.output.action, b.output.action);
  EXPECT_EQ(a.output.rule, b.output.rule);
  EXPECT_EQ(a.output.support, b.output.support);
  EXPECT_EQ(a.output.has_direction, b.output.has_direction);
  EXPECT_EQ(a.output.direction, b.output.direction);
  EXPECT_EQ(a.output.has_power, b.output.has_power);
  EXPECT_EQ(a.output.power, b.output.power);
}

TEST(DecisionMemo, AnswersAsTheEngineForNeighbouringPercepts) {
  ga::Rng rng(31);
  const ga::Alphabet alphabet(SkillSet::full(Mode::Native));
  DecisionMemo memo(6);  // 64 slots: fills up, so the full memo is checked too
  int compared = 0;
  for (int k = 0; k < 30; ++k) {
    const RuleSet rules = ga::decode(ga::random_chromosome(rng, alphabet, 64));
    if (rules.rules.empty()) continue;
    EngineOptions options;
    options.mode = Mode::Native;
    const Engine engine(rules, default_membership(Environment::SimpleSoccer), options);
    memo.use(engine);
    for (int i = 0; i < 20; ++i) {
      Percept p{ga::chance(rng, 0.7), 20 * ga::uniform01(rng), 360 * ga::uniform01(rng) - 180,
                ga::chance(rng, 0.7), 60 * ga::uniform01(rng), 360 * ga::uniform01(rng) - 180};
      // The percept, then six neighbours differing in one field each (doubles by one ulp), twice.
      std::vector<Percept> ps{p};
      for (int f = 0; f < 6; ++f) {
        Percept q = p;
        switch (f) {
          case 0: q.ball_visible = !q.ball_visible; break;
          case 1: q.ball_distance = std::nextafter(q.ball_distance, 100.0); break;
          case 2: q.ball_direction = std::nextafter(q.ball_direction, 180.0); break;
          case 3: q.goal_visible = !q.goal_visible; break;
          case 4: q.goal_distance = std::nextafter(q.goal_distance, 100.0); break;
          case 5: q.goal_direction = std::nextafter(q.goal_direction, 180.0); break;
        }
        ps.push_back(q);
      }
      for (int pass = 0; pass < 2; ++pass)
        for (const Percept& q : ps) {
          expect_same(memo.decide(q), engine.decide(q));
          ++compared;
        }
    }
  }
  EXPECT_GT(memo.hits(), 0);
  EXPECT_GT(compared, 5000);
}

}  // namespace
