#include <gtest/gtest.h>

#include "brain/config_reader.hpp"
#include "brain/skillset.hpp"

namespace {

using namespace brain;

TEST(SkillSet, ReadsYaml) {
  const SkillSet s =
      parse_skillset("mode: native\nactions: [Turn, Dash, Kick, Hunt]\nvisible_premise: true\n", "s.yaml");
  EXPECT_EQ(s.mode, Mode::Native);
  EXPECT_TRUE(s.allows(Action::Hunt));
  EXPECT_FALSE(s.allows(Action::Dribble));
  EXPECT_TRUE(s.allows(Term::Visible));
  EXPECT_FALSE(s.allows(Direction::TowardGoal));
}

// Opponent premises are ours, not the thesis's: a skill set has them only when it says so, and a
// rule that uses one fits no other.
TEST(SkillSet, OpponentPremisesOnlyWhenAsked) {
  const SkillSet thesis = parse_skillset("mode: emulation\nactions: [Turn, Kick]\n", "s.yaml");
  EXPECT_FALSE(thesis.allows(Object::Opponent));
  EXPECT_TRUE(thesis.allows(Object::Ball));
  EXPECT_EQ(skillset_yaml(thesis, "").find("opponent_premise"), std::string::npos);
  const SkillSet ours =
      parse_skillset("mode: emulation\nactions: [Turn, Kick]\nopponent_premise: true\n", "s.yaml");
  EXPECT_TRUE(ours.allows(Object::Opponent));
  EXPECT_EQ(parse_skillset(skillset_yaml(ours, ""), "again"), ours);
  Rule r;
  r.premises.push_back({Object::Opponent, false, Term::Near, Connector::And});
  r.consequent = {Action::Turn, Direction::Right, std::nullopt};
  EXPECT_EQ(violation(r, ours), "");
  EXPECT_EQ(violation(r, thesis), "the Opponent premise is not in this skill set");
}

void expect_config_error(const std::string& yaml, const std::string& fragment) {
  try {
    parse_skillset(yaml, "skills.yaml");
    FAIL() << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SkillSet, BadValuesNameTheKeyAndLine) {
  expect_config_error("mode: fast\nactions: [Turn]\n", "skills.yaml:1:7: key 'mode'");
  expect_config_error("mode: native\nactions: [Turn, Fly]\n", "key 'actions[1]': unknown action 'Fly'");
  expect_config_error("mode: native\nactions: [Turn]\nvisibel_premise: true\n",
                      "'visibel_premise': unknown key");
  expect_config_error("mode: native\n", "missing key 'actions'");
  expect_config_error("mode: [native\n", "skills.yaml:");
  expect_config_error("mode: native\nactions: [Turn]\ntoward_directions: 3\n", "expected true or false");
}

}  // namespace
