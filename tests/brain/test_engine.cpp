#include <gtest/gtest.h>

#include "brain/engine.hpp"
#include "brain/rule_text.hpp"

namespace {

using namespace brain;

Percept ball_at(double distance, double direction = 0) {
  Percept p;
  p.ball_visible = true;
  p.ball_distance = distance;
  p.ball_direction = direction;
  return p;
}

Percept with_goal(Percept p, double distance, double direction) {
  p.goal_visible = true;
  p.goal_distance = distance;
  p.goal_direction = direction;
  return p;
}

Engine engine(const std::string& text, EngineOptions options = {}) {
  return Engine(parse_rules(text, "test", SkillSet::full(options.mode)),
                default_membership(Environment::SimpleSoccer), options);
}

// SimpleSoccer defaults: Near = [2, 4, 4, 6], SlightlyNear = [4, 6, 6, 8], power VeryLow =
// [0, 0, 5, 20], Low = [5, 20, 20, 35], MediumPower = [35, 50, 50, 65].

TEST(Engine, FiresAFullyTrueRuleAtTheSetsPeak) {
  const Decision d = engine("if Ball is Near then Kick Low").decide(ball_at(4));
  ASSERT_TRUE(d.fired);
  EXPECT_EQ(d.output.action, Action::Kick);
  EXPECT_DOUBLE_EQ(d.output.support, 1.0);
  EXPECT_TRUE(d.output.has_power);
  EXPECT_DOUBLE_EQ(d.output.power, 20.0);
  EXPECT_FALSE(d.output.has_direction);  // emulation mode kicks straight ahead
  EXPECT_EQ(d.output.rule, 0);
}

TEST(Engine, ClipsTheConsequentAtTheRulesTruth) {
  // Near(5) = 0.5; VeryLow clipped at 0.5 is maximal on [0, 12.5].
  const Decision d = engine("if Ball is Near then Kick VeryLow").decide(ball_at(5));
  EXPECT_DOUBLE_EQ(d.output.support, 0.5);
  EXPECT_DOUBLE_EQ(d.output.power, 6.25);
}

TEST(Engine, MeanOfMaximumAveragesAllMaximalPlateausByLength) {
  // Both rules at 0.5: VeryLow is maximal on [0, 12.5], MediumPower on [42.5, 57.5]; the
  // weaker third rule does not reach the maximum and so does not move it.
  const Engine e = engine(
      "if Ball is Near then Kick VeryLow\n"
      "if Ball is SlightlyNear then Kick MediumPower\n"
      "if Goal is Straight then Kick VeryHigh\n");
  const Decision d = e.decide(with_goal(ball_at(5), 10, 15));  // Straight(15) = 0.25
  EXPECT_DOUBLE_EQ(d.output.power, (12.5 * 6.25 + 15 * 50) / 27.5);
}

TEST(Engine, MeanOfMaximumAveragesPointsWhenEveryPlateauIsAPoint) {
  const Engine e = engine("if Ball is Near then Kick Low\nif Ball is Near then Kick High");
  EXPECT_DOUBLE_EQ(e.decide(ball_at(4)).output.power, 50.0);  // peaks at 20 and 80
}

TEST(Engine, AndIsMinOrIsMaxAndAndBindsTighter) {
  // Near(4.5) = 0.75, SlightlyNear(4.5) = 0.25.
  EXPECT_DOUBLE_EQ(
      engine("if Ball is Near and Ball is SlightlyNear then Dash Low").decide(ball_at(4.5)).output.support,
      0.25);
  EXPECT_DOUBLE_EQ(
      engine("if Ball is Near or Ball is SlightlyNear then Dash Low").decide(ball_at(4.5)).output.support,
      0.75);
  // Near(4) = 1, Far(4) = 0, Straight(90) = 0: Near or (Far and Straight) = 1, whereas reading
  // left to right, (Near or Far) and Straight, would give 0.
  const Percept p = with_goal(ball_at(4), 10, 90);
  EXPECT_DOUBLE_EQ(
      engine("if Ball is Near or Ball is Far and Goal is Straight then Dash Low").decide(p).output.support,
      1.0);
  EXPECT_DOUBLE_EQ(
      engine("if Ball is Far and Goal is Straight or Ball is Near then Dash Low").decide(p).output.support,
      1.0);
}

TEST(Engine, IsNotIsTheComplement) {
  EXPECT_DOUBLE_EQ(engine("if Ball is not Near then Dash Low").decide(ball_at(4.5)).output.support, 0.25);
}

TEST(Engine, AnUnseenObjectBelongsToNoSet) {
  const Percept nothing;  // neither ball nor goal seen
  const Decision d = engine("if Ball is not Near then Dash Low").decide(nothing);
  ASSERT_TRUE(d.fired);
  EXPECT_DOUBLE_EQ(d.output.support, 1.0);
  EXPECT_FALSE(engine("if Ball is Near then Dash Low").decide(nothing).fired);
  EXPECT_DOUBLE_EQ(
      engine("if Goal is not Far and Ball is not At then Dash Low").decide(nothing).output.support, 1.0);
}

TEST(Engine, UnseenCanAlsoMeanUnknown) {
  EngineOptions zero;
  zero.unseen = Unseen::Zero;
  const Percept nothing;
  EXPECT_FALSE(engine("if Ball is not Near then Dash Low", zero).decide(nothing).fired);
  EXPECT_FALSE(engine("if Goal is not Far or Ball is Near then Dash Low", zero).decide(nothing).fired);
  EXPECT_DOUBLE_EQ(engine("if Ball is not Near then Dash Low", zero).decide(ball_at(4.5)).output.support,
                   0.25);
}

TEST(Engine, VisibleIsCrispAndItsNegationIsItsComplement) {
  const Engine e = engine("if Ball is not Visible then Hunt\nif Ball is Visible then GoToBall Low");
  const Decision unseen = e.decide(Percept{});
  ASSERT_TRUE(unseen.fired);
  EXPECT_EQ(unseen.output.action, Action::Hunt);
  EXPECT_FALSE(unseen.output.has_power);
  EXPECT_EQ(e.decide(ball_at(30)).output.action, Action::GoToBall);
}

// A player that must get past a defender reads where the nearest opponent is, as it reads the
// ball and the goal; an opponent it does not see belongs to no set.
TEST(Engine, OpponentPremisesReadTheNearestOpponent) {
  const Engine e = engine(
      "if Opponent is Near and Opponent is Straight then Turn Right\n"
      "if Ball is Near then Kick Low");
  Percept p = ball_at(2.5);  // Near(2.5) = 0.25
  p.opponent_visible = true;
  p.opponent_distance = 5;  // Near(5) = 0.5
  p.opponent_direction = 0;
  const Decision near = e.decide(p);
  EXPECT_EQ(near.output.action, Action::Turn);
  EXPECT_DOUBLE_EQ(near.output.support, 0.5);
  p.opponent_direction = 90;  // not Straight
  EXPECT_EQ(e.decide(p).output.action, Action::Kick);
  p.opponent_visible = false;
  p.opponent_direction = 0;
  EXPECT_EQ(e.decide(p).output.action, Action::Kick);
  EXPECT_DOUBLE_EQ(engine("if Opponent is not Near then Dash Low").decide(ball_at(0)).output.support, 1.0);
}

TEST(Engine, TheStrongestActionWinsAndTiesGoToTheEarlierRule) {
  const std::string kick = "if Ball is Near then Kick Low\n";
  const std::string dash = "if Ball is SlightlyNear then Dash High\n";
  EXPECT_EQ(engine(kick + dash).decide(ball_at(4.5)).output.action, Action::Kick);  // 0.75 > 0.25
  EXPECT_EQ(engine(kick + dash).decide(ball_at(5.5)).output.action, Action::Dash);  // 0.25 < 0.75
  EXPECT_EQ(engine(kick + dash).decide(ball_at(5)).output.action, Action::Kick);    // tie
  EXPECT_EQ(engine(dash + kick).decide(ball_at(5)).output.action, Action::Dash);    // tie
  const Decision d = engine(dash + kick).decide(ball_at(5));
  EXPECT_EQ(d.output.rule, 0);
}

TEST(Engine, NoRuleFiringMeansNoDecision) {
  const Decision d = engine("if Ball is VeryFar then Dash Low").decide(ball_at(1));
  EXPECT_FALSE(d.fired);
}

TEST(Engine, NativeModeGivesDirectionAndPower) {
  EngineOptions native;
  native.mode = Mode::Native;
  const Decision kick = engine("if Ball is Near then Kick Left High", native).decide(ball_at(4));
  EXPECT_TRUE(kick.output.has_direction);
  EXPECT_DOUBLE_EQ(kick.output.direction, -45.0);
  EXPECT_DOUBLE_EQ(kick.output.power, 80.0);
  const Decision turn = engine("if Ball is Near then Turn SlightlyRight", native).decide(ball_at(4));
  EXPECT_DOUBLE_EQ(turn.output.direction, 20.0);
  EXPECT_FALSE(turn.output.has_power);
}

TEST(Engine, TowardDirectionsFollowTheTarget) {
  EngineOptions native;
  native.mode = Mode::Native;
  const Engine e = engine("if Ball is Near then Dash TowardBall High", native);
  EXPECT_DOUBLE_EQ(e.decide(ball_at(4, 12)).output.direction, 12.0);
  // Half-width 20 clipped at 0.5 spans 165..185, cut by the universe at 180.
  EXPECT_DOUBLE_EQ(e.decide(ball_at(5, 175)).output.direction, 172.5);
  const Engine g = engine("if Ball is Near then Kick TowardGoal High", native);
  EXPECT_FALSE(g.decide(ball_at(4)).fired);  // the goal is unseen: nowhere to kick toward
  EXPECT_DOUBLE_EQ(g.decide(with_goal(ball_at(4), 20, -30)).output.direction, -30.0);
}

TEST(Engine, FuzzyliteCompatibleModeSamplesTheFirstPlateau) {
  EngineOptions fl;
  fl.defuzzifier = Defuzzifier::FuzzyliteMeanOfMaximum;
  const Engine e = engine("if Ball is Near then Kick VeryLow", fl);
  EXPECT_DOUBLE_EQ(e.decide(ball_at(5)).output.power, 6.5);  // samples 0.5 .. 12.5
  EXPECT_DOUBLE_EQ(e.decide(ball_at(4)).output.power, 2.5);  // samples 0.5 .. 4.5
  // Two equal plateaus: fuzzylite keeps the first, the analytic mean averages both.
  const std::string two = "if Ball is Near then Kick VeryLow\nif Ball is Near then Kick VeryHigh";
  EXPECT_DOUBLE_EQ(engine(two, fl).decide(ball_at(4)).output.power, 2.5);
  EXPECT_DOUBLE_EQ(engine(two).decide(ball_at(4)).output.power, 50.0);
}

TEST(Engine, EvaluateReportsEveryActionInOrderOfAppearance) {
  const Engine e =
      engine("if Ball is Far then Dash Low\nif Ball is Near then Kick Low\nif Ball is At then Dash High");
  const auto all = e.evaluate(ball_at(4));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].action, Action::Dash);
  EXPECT_EQ(all[0].support, 0.0);
  EXPECT_EQ(all[1].action, Action::Kick);
  EXPECT_EQ(all[1].support, 1.0);
}

TEST(Engine, RejectsRulesThatDoNotFitItsMode) {
  const RuleSet emulation = parse_rules("if Ball is Near then Dash Low", "x");
  EngineOptions native;
  native.mode = Mode::Native;
  EXPECT_THROW(Engine(emulation, default_membership(Environment::SimpleSoccer), native),
               std::invalid_argument);
}

TEST(Engine, InputsBeyondTheUniverseAreClamped) {
  const Engine e = engine("if Ball is VeryFar then Dash Low");
  EXPECT_DOUBLE_EQ(e.decide(ball_at(500)).output.support, 1.0);
}

}  // namespace
