// Every setting word is written and read through one table per enum: what to_yaml writes,
// load_experiment reads back, and a wrong word lists the choices.
#include <gtest/gtest.h>

#include "brain/engine.hpp"
#include "brain/membership.hpp"
#include "evaluation/fitness.hpp"
#include "ga/operators.hpp"
#include "ga/selection.hpp"
#include "robocup/pitch.hpp"
#include "skills/player.hpp"

namespace {

template <typename E, std::size_t N>
void expect_round_trip(const brain::WordTable<E, N>& table) {
  for (std::size_t i = 0; i < N; ++i) {
    const E e = static_cast<E>(i);
    ASSERT_TRUE(table.parse(table.word(e)).has_value()) << table.word(e);
    EXPECT_EQ(*table.parse(table.word(e)), e) << table.word(e);
  }
  EXPECT_FALSE(table.parse("no-such-word").has_value());
}

TEST(WordTables, EveryWordReadsBackAsItsValue) {
  expect_round_trip(ga::kSelectionWords);
  expect_round_trip(ga::kCrossoverWords);
  expect_round_trip(skills::kDefaultActionWords);
  expect_round_trip(skills::kSourceWords);
  expect_round_trip(brain::kUnseenWords);
  expect_round_trip(brain::kTieWords);
  expect_round_trip(brain::kEnvironmentWords);
  expect_round_trip(evaluation::kFitnessWords);
  expect_round_trip(robocup::kEpisodeEndWords);
}

TEST(WordTables, WordsAsConfigurationsSpellThem) {
  EXPECT_EQ(ga::kSelectionWords.word(ga::SelectionMethod::Elitist), "elitist");
  EXPECT_EQ(skills::kDefaultActionWords.word(skills::DefaultAction::Hunt1), "hunt1");
  EXPECT_EQ(evaluation::word(evaluation::FitnessFunction::SimpleSoccer), "simplesoccer");
  EXPECT_EQ(robocup::word(robocup::EpisodeEnd::BallOut), "ball_out");
  EXPECT_EQ(brain::kEnvironmentWords.list(), "simplesoccer, robocup");
  EXPECT_FALSE(ga::kSelectionWords.parse("Roulette").has_value());  // configurations spell one way
}

}  // namespace
