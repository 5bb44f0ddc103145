// The hand-coded skills (thesis Table 2) and hunt actions (Table 3) against a recording body.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "brain/rule_text.hpp"
#include "skills/player.hpp"

namespace {

using namespace brain;
using skills::DefaultAction;

struct Recorder : skills::Body {
  bool aims = true;
  std::vector<std::string> log;
  bool directional() const override { return aims; }
  void turn(double d) override { log.push_back("turn " + std::to_string(static_cast<int>(d))); }
  void dash(double d, double p) override {
    log.push_back("dash " + std::to_string(static_cast<int>(d)) + " " + std::to_string(static_cast<int>(p)));
  }
  void kick(double d, double p) override {
    log.push_back("kick " + std::to_string(static_cast<int>(d)) + " " + std::to_string(static_cast<int>(p)));
  }
};

skills::Senses sees(double ball_distance, double ball_direction, bool kickable, bool goal = false,
                    double goal_direction = 0) {
  skills::Senses s;
  s.percept.ball_visible = ball_distance >= 0;
  s.percept.ball_distance = ball_distance;
  s.percept.ball_direction = ball_direction;
  s.percept.goal_visible = goal;
  s.percept.goal_distance = 10;
  s.percept.goal_direction = goal_direction;
  s.ball_kickable = kickable;
  return s;
}

struct Fixture {
  Fixture(const std::string& rules, DefaultAction d = DefaultAction::None, Mode mode = Mode::Emulation)
      : engine(parse_rules(rules, "test", SkillSet::full(mode)),
               default_membership(Environment::SimpleSoccer), EngineOptions{mode}),
        player(engine, d, 1) {}
  std::vector<std::string> run(const std::vector<skills::Senses>& cycles) {
    for (const auto& s : cycles) player.act(s, body);
    return body.log;
  }
  Engine engine;
  skills::Player player;
  Recorder body;
};

// Power VeryHigh defuzzifies to 97.5 at full support; Low to 20.

TEST(Skills, DribbleTowardGoalKicksThenDashesTowardTheGoal) {
  Fixture f("if Ball is At then DribbleTowardGoal VeryHigh");
  EXPECT_EQ(f.run({sees(1, 0, true, true, 30), sees(1, 0, true, true, 30)}),
            (std::vector<std::string>{"kick 30 97", "dash 30 97"}));
}

TEST(Skills, ASkillThatTurnsFirstWhenTheBodyCannotAim) {
  Fixture f("if Ball is At then DribbleTowardGoal VeryHigh");
  f.body.aims = false;
  EXPECT_EQ(f.run({sees(1, 0, true, true, 30), sees(1, 0, true, true, 0), sees(1, 0, true, true, 0)}),
            (std::vector<std::string>{"turn 30", "kick 0 97", "dash 0 97"}));
}

TEST(Skills, KickTowardGoalNeedsTheGoalAndTheBall) {
  Fixture f("if Ball is At then KickTowardGoal Low");
  EXPECT_EQ(f.run({sees(1, 0, true, false), sees(1, 0, false, true, 10), sees(1, 0, true, true, -40)}),
            (std::vector<std::string>{"kick -40 20"}));
}

// Shoot kicks where the body says the best shot goes (it alone knows where the opponents are),
// and, like KickTowardGoal, needs the ball at its feet and a known goal.
TEST(Skills, ShootKicksWhereTheBodyAims) {
  Fixture f("if Ball is At then Shoot Low");
  skills::Senses open = sees(1, 0, true, true, 30);
  open.shot_direction = -12;
  skills::Senses no_shot = sees(1, 0, true, true, 30);
  EXPECT_EQ(f.run({open, no_shot, sees(1, 0, false, true, 30)}), (std::vector<std::string>{"kick -12 20"}));
  f.body.aims = false;
  f.body.log.clear();
  EXPECT_EQ(f.run({open, open}), (std::vector<std::string>{"turn -12", "kick 0 20"}));
}

TEST(Skills, GoToBallKeepsGoingUntilTheBallIsKickable) {
  Fixture f("if Ball is VeryFar then GoToBall Low");  // fires only at the start
  EXPECT_EQ(
      f.run({sees(30, 10, false), sees(8, 5, false), sees(3, -4, false), sees(1, 0, true), sees(1, 0, true)}),
      (std::vector<std::string>{"dash 10 20", "dash 5 20", "dash -4 20"}));
}

TEST(Skills, RunTowardBallDashesOnce) {
  Fixture f("if Ball is Far then RunTowardBall Low");
  EXPECT_EQ(f.run({sees(14, 12, false), sees(-1, 0, false)}), (std::vector<std::string>{"dash 12 20"}));
}

TEST(Skills, EmulationDashAndKickGoStraightAhead) {
  Fixture f("if Ball is At then Kick Low\nif Ball is Far then Dash Low");
  EXPECT_EQ(f.run({sees(1, 40, true), sees(14, 40, false)}),
            (std::vector<std::string>{"kick 0 20", "dash 0 20"}));
}

TEST(Skills, NativeDashAndKickTakeTheirDirection) {
  Fixture f("if Ball is At then Kick Right Low\nif Ball is Far then Dash TowardBall Low", DefaultAction::None,
            Mode::Native);
  EXPECT_EQ(f.run({sees(1, 0, true), sees(14, 33, false)}),
            (std::vector<std::string>{"kick 45 20", "dash 33 20"}));
}

TEST(Skills, DefaultActionWhenNoRuleFiresOrTheSkillCannotAct) {
  // Hunt 1 (Goto Ball): the ball seen but out of reach, so dash toward it.
  Fixture none_fired("if Ball is At then Dribble Low", DefaultAction::Hunt1);
  EXPECT_EQ(none_fired.run({sees(10, 25, false)}), (std::vector<std::string>{"dash 25 100"}));
  Fixture cannot_act("if Ball is Far then KickTowardGoal Low", DefaultAction::Hunt1);
  EXPECT_EQ(cannot_act.run({sees(14, -5, false)}), (std::vector<std::string>{"dash -5 100"}));
  // DoNothing is a decision: no hunt.
  Fixture idle("if Ball is Far then DoNothing", DefaultAction::Hunt1);
  EXPECT_TRUE(idle.run({sees(14, -5, false)}).empty());
}

TEST(Skills, HuntRunsKeepTheirDirectionWhileTheBallIsUnseen) {
  Fixture f("if Ball is At then Dribble Low", DefaultAction::Hunt2);
  const auto log = f.run(std::vector<skills::Senses>(12, sees(-1, 0, false)));
  ASSERT_EQ(log.size(), 12u);
  for (int i = 1; i < skills::kHuntTicks; ++i) EXPECT_EQ(log[static_cast<std::size_t>(i)], log[0]);
  // A fresh random direction after the run (equal only by chance).
  EXPECT_EQ(log[0].rfind("dash ", 0), 0u);
}

TEST(Skills, HuntThreeTurnsNinetyDegrees) {
  Fixture f("if Ball is At then Dribble Low", DefaultAction::Hunt3);
  for (const std::string& s : f.run(std::vector<skills::Senses>(20, sees(-1, 0, false))))
    EXPECT_TRUE(s == "turn 90" || s == "turn -90") << s;
}

TEST(Skills, HuntIsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    Fixture f("if Ball is At then Dribble Low", DefaultAction::Hunt1);
    f.player.reset(seed);
    return f.run(std::vector<skills::Senses>(40, sees(-1, 0, false)));
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

}  // namespace
