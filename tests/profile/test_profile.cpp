// The player profile and the rule file that carries it: what is written reads back the same,
// and bad input is an error that names the file, line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"
#include "support/error_of.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using profile::parse_rule_file;
using profile::Profile;
using profile::RuleFile;
using test_support::error_of;

const char* kProfile =
    "# a test rule set\n"
    "#| profile: 1\n"
    "#| mode: emulation\n"
    "#| actions: [Turn, Dash, Kick, GoToBall]\n"
    "#| visible_premise: false\n"
    "#| toward_directions: false\n"
    "#| default_action: hunt2\n"
    "#| unseen: zero\n"
    "#| ties: last_rule\n"
    "#| directional: true\n"
    "#| membership: default\n"
    "\n"
    "if Ball is At then Kick High\n";

// kProfile with line `line` (1-based) replaced.
std::string with_line(int line, const std::string& text) {
  std::string s = kProfile;
  std::size_t at = 0;
  for (int i = 1; i < line; ++i) at = s.find('\n', at) + 1;
  return s.replace(at, s.find('\n', at) - at, text);
}

TEST(RuleFile, ReadsEveryKeyOfTheProfile) {
  const RuleFile f = parse_rule_file(kProfile, "t.rules");
  ASSERT_TRUE(f.has_profile);
  EXPECT_EQ(f.header, std::vector<std::string>{"# a test rule set"});
  EXPECT_EQ(f.profile.skills.mode, brain::Mode::Emulation);
  EXPECT_TRUE(f.profile.skills.allows(brain::Action::GoToBall));
  EXPECT_FALSE(f.profile.skills.allows(brain::Action::Dribble));
  EXPECT_EQ(f.profile.default_action, skills::DefaultAction::Hunt2);
  EXPECT_EQ(f.profile.unseen, brain::Unseen::Zero);
  EXPECT_EQ(f.profile.ties, brain::TieBreak::LastRule);
  EXPECT_TRUE(f.profile.directional);
  EXPECT_FALSE(f.profile.membership);
  EXPECT_EQ(f.profile.engine().unseen, brain::Unseen::Zero);
  EXPECT_EQ(f.profile.engine().ties, brain::TieBreak::LastRule);
  EXPECT_EQ(profile::to_text(f), kProfile);
}

TEST(RuleFile, WithoutAProfileItPlaysAsTheFallback) {
  Profile fallback;
  fallback.default_action = skills::DefaultAction::None;
  const RuleFile f = parse_rule_file("if Ball is At then Kick High\n", "t.rules", fallback);
  EXPECT_FALSE(f.has_profile);
  EXPECT_EQ(f.profile, fallback);
  // The documented defaults: every word in emulation mode, Goto Ball, complement, first rule.
  const Profile d;
  EXPECT_EQ(d.skills, brain::SkillSet::full());
  EXPECT_EQ(d.default_action, skills::DefaultAction::Hunt1);
  EXPECT_EQ(d.unseen, brain::Unseen::Complement);
  EXPECT_EQ(d.ties, brain::TieBreak::FirstRule);
  EXPECT_FALSE(d.directional);
}

TEST(RuleFile, CustomMembershipIsWrittenOutAndReadBack) {
  Profile p;
  brain::Membership m = brain::default_membership(brain::Environment::RoboCup);
  m.distance_sets[0].d = 2.125;  // At
  m.toward_half_width = 17.5;
  p.membership = m;
  const RuleFile f{{"# custom"}, true, p, parse_rule_file("if Ball is At then Kick High\n", "x").rules};
  const std::string text = profile::to_text(f);
  const RuleFile back = parse_rule_file(text, "back.rules");
  ASSERT_TRUE(back.profile.membership);
  EXPECT_EQ(*back.profile.membership, m);
  EXPECT_EQ(back.profile, p);
  EXPECT_EQ(profile::to_text(back), text);
}

TEST(RuleFile, MembershipFileIsBesideTheRuleFile) {
  const test_support::ScratchDir dir("profile");
  fs::copy_file(test_support::source_path("rulesets/membership/robocup.yaml"), dir.path() / "mine.yaml");
  const std::string text = with_line(11, "#| membership: mine.yaml");
  const RuleFile f = parse_rule_file(text, (dir.path() / "t.rules").string());
  ASSERT_TRUE(f.profile.membership);
  EXPECT_EQ(*f.profile.membership, brain::default_membership(brain::Environment::RoboCup));
  const std::string err =
      error_of([&] { parse_rule_file(with_line(11, "#| membership: gone.yaml"), "t.rules"); });
  EXPECT_NE(err.find("t.rules:11:"), std::string::npos) << err;
  EXPECT_NE(err.find("gone.yaml"), std::string::npos) << err;
}

// Every rule file we ship reads with its profile and prints back byte for byte.
TEST(RuleFile, ShippedFilesPrintBackIdentically) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(test_support::source_path("rulesets"))) {
    if (entry.path().extension() != ".rules") continue;
    ++files;
    const std::string text = brain::read_text_file(entry.path());
    const RuleFile f = parse_rule_file(text, entry.path().string());
    EXPECT_TRUE(f.has_profile) << entry.path();
    EXPECT_EQ(profile::to_text(f), text) << entry.path();
  }
  EXPECT_EQ(files, 5);
}

struct BadProfile {
  int line;
  std::string text, expected;
};

TEST(RuleFile, BadProfilesAreLocatedErrors) {
  const std::vector<BadProfile> cases{
      {3, "#| mode: [emulation", "t.rules:"},  // YAML syntax
      {5, "#| visible_premise: maybe", "t.rules:5:"},
      {7, "#| default_action: hunt9", "t.rules:7:"},
      {9, "#| tie: last_rule", "t.rules:"},            // unknown key (and 'ties' missing)
      {10, "#| directionl: true", "directionl"},       // unknown key
      {2, "#| profile: 3", "t.rules:2:"},              // a later format
      {2, "#| profile: 2", "lacks 'simulator'"},       // version 2 records the world
      {4, "#| actions: [Turn, Dash]", "t.rules:13:"},  // the rule's Kick is not in the skill set
      {3, "#| mode: native", "t.rules:13:"},           // Kick High lacks its direction in native mode
  };
  for (const BadProfile& c : cases) {
    const std::string err = error_of([&] { parse_rule_file(with_line(c.line, c.text), "t.rules"); });
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.text << ": " << err;
  }
  // Where YAML itself has no line to give, the reader still names one.
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"#| [a]: 1", "t.rules:1:4: a key that is not a plain word"},
           {"#| profile 1", "t.rules:1:4: expected a YAML mapping"},
           {"#|", "t.rules:1:1: an empty player profile"},
           {"  #| profile: 1", "t.rules:1:1: a player profile line (\"#|\") must start"}}) {
    const std::string err =
        error_of([&] { parse_rule_file(text + "\nif Ball is At then Kick High\n", "t.rules"); });
    EXPECT_NE(err.find(expected), std::string::npos) << text << ": " << err;
  }
  // Every key is required.
  const std::string missing = error_of([&] { parse_rule_file(with_line(8, "#"), "t.rules"); });
  EXPECT_NE(missing.find("lacks 'unseen'"), std::string::npos) << missing;
  // A direction word where emulation mode takes none.
  const std::string direction = error_of([&] {
    parse_rule_file(std::string(kProfile) + "\nif Ball is At then Kick High Straight\n", "t.rules");
  });
  EXPECT_NE(direction.find("t.rules:15:"), std::string::npos) << direction;
  // The profile belongs at the head.
  const std::string late =
      error_of([&] { parse_rule_file(std::string(kProfile) + "#| ties: first_rule\n", "t.rules"); });
  EXPECT_NE(late.find("t.rules:14:1: a player profile line"), std::string::npos) << late;
}

// kProfile as version 2, recording `world` (YAML lines after "simulator:") after membership.
std::string with_world(const std::string& world) {
  std::string s = with_line(2, "#| profile: 2");
  const std::string membership = "#| membership: default\n";
  return s.insert(s.find(membership) + membership.size(), "#| simulator:" + world + "\n");
}

// A profile records the SimpleSoccer its rule set was evolved in, every key of it, and reads it
// back the same; an older profile, which records none, prints back as it was.
TEST(RuleFile, TheWorldItWasEvolvedInReadsBackTheSame) {
  const simplesoccer::Config chapter6 =
      simplesoccer::load_config(test_support::source_path("simplesoccer/config/chapter6.yaml"));
  RuleFile f = parse_rule_file(kProfile, "t.rules");
  EXPECT_EQ(f.profile.world, profile::World::Unknown);
  f.profile.world = profile::World::SimpleSoccer;
  f.profile.simulator = chapter6;
  const std::string text = profile::to_text(f);
  EXPECT_NE(text.find("#| profile: 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#| simulator:\n#|   field:\n#|     length: 61\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#|     angle: 90\n#|     length: 5\n"), std::string::npos) << text;
  const RuleFile back = parse_rule_file(text, "t.rules");
  EXPECT_EQ(back.profile.world, profile::World::SimpleSoccer);
  EXPECT_EQ(back.profile.simulator, chapter6);
  EXPECT_EQ(back.profile, f.profile);
  EXPECT_EQ(profile::to_text(back), text);
  // Another world is another profile, but not another player.
  RuleFile other = back;
  other.profile.simulator.view_angle = 135;
  EXPECT_NE(other.profile, back.profile);
  EXPECT_TRUE(profile::differences(other.profile, back.profile).empty());

  // Keys a hand-written world leaves out keep SimpleSoccer's defaults.
  const RuleFile partial = parse_rule_file(with_world("\n#|   vision: {angle: 90}"), "t.rules");
  simplesoccer::Config expected;
  expected.view_angle = 90;
  EXPECT_EQ(partial.profile.simulator, expected);
  // `none`: evolved in no SimpleSoccer.
  const RuleFile none = parse_rule_file(with_world(" none"), "t.rules");
  EXPECT_EQ(none.profile.world, profile::World::None);
  EXPECT_EQ(profile::to_text(none), with_world(" none"));
  EXPECT_EQ(profile::to_text(parse_rule_file(kProfile, "t.rules")), kProfile);
}

// A bad recorded world stops the reader at the rule file's line, naming the key.
TEST(RuleFile, ABadRecordedWorldIsALocatedError) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"\n#|   vision:\n#|     angle: 200", "t.rules:14:15: simulator.vision.angle: must be in (0, 180)"},
      {"\n#|   vision:\n#|     colour: red", "t.rules:14:8: simulator.vision.colour: unknown key"},
      {"\n#|   weather: rain", "t.rules:13:6: simulator.weather: unknown key"},
      {"\n#|   game: {tick_limit: 2000000000}", "simulator.game.tick_limit: must be an integer in"},
      {"\n#|   field: {length: 60}", "t.rules:13:6: simulator: field.length: must be odd"},
      {"\n#|   ? [a]\n#|   : 1", "t.rules:13:"},
      {" [default]", "t.rules:12:15: key 'simulator': expected the SimpleSoccer configuration"},
      {" maybe", "t.rules:12:15: key 'simulator': expected the SimpleSoccer configuration"},
      {"", "t.rules:12:4: key 'simulator' is empty"},
  };
  for (const auto& [world, expected] : cases) {
    const std::string err = error_of([&] { parse_rule_file(with_world(world), "t.rules"); });
    EXPECT_NE(err.find(expected), std::string::npos) << world << ": " << err;
  }
  // Version 1 has no world to record.
  std::string v1 = with_world(" none");
  v1.replace(v1.find("profile: 2"), 10, "profile: 1");
  const std::string err = error_of([&] { parse_rule_file(v1, "t.rules"); });
  EXPECT_NE(err.find("t.rules:12:15: key 'simulator': a version 1 profile records no simulator"),
            std::string::npos)
      << err;
}

TEST(RuleFile, HeaderLinesLoseTrailingBlanksAndCarriageReturns) {
  // Found by fuzz_rules: a header line ending in two carriage returns printed back differently.
  const RuleFile f = parse_rule_file("# a \r\r\nif Ball is At then Kick High\r\n", "t.rules");
  EXPECT_EQ(f.header, std::vector<std::string>{"# a"});
  EXPECT_EQ(parse_rule_file(profile::to_text(f), "printed").header, f.header);
}

TEST(RuleFile, ColumnsOfProfileErrorsAreTheFiles) {
  const std::string err =
      error_of([&] { parse_rule_file(with_line(6, "#| toward_directions: sometimes"), "t.rules"); });
  EXPECT_NE(err.find("t.rules:6:23"), std::string::npos) << err;
}

}  // namespace
