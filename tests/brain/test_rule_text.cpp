#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "brain/rule_text.hpp"
#include "ga/chromosome.hpp"
#include "support/error_of.hpp"
#include "support/source_path.hpp"

namespace {

using namespace brain;

const std::string kRulesets = test_support::source_path("rulesets/");
// The rule sets of thesis 4.7.6 transcribed exactly as printed (words, parentheses, line breaks).
const std::string kAsPrinted = test_support::source_path("tests/brain/fixtures/");

TEST(RuleText, ParsesTheThesisExample) {
  const RuleSet rs = parse_rules("if Ball is Near and Goal is not Far then KickTowardGoal Low", "x");
  ASSERT_EQ(rs.rules.size(), 1u);
  const Rule& r = rs.rules[0];
  ASSERT_EQ(r.premises.size(), 2u);
  EXPECT_EQ(r.premises[0], (Premise{Object::Ball, false, Term::Near, Connector::And}));
  EXPECT_EQ(r.premises[1], (Premise{Object::Goal, true, Term::Far, Connector::And}));
  EXPECT_EQ(r.consequent, (Consequent{Action::KickTowardGoal, std::nullopt, Power::Low}));
}

TEST(RuleText, AndBindsTighterThanOrAndParenthesesOnlyGroup) {
  const RuleSet a = parse_rules("if Ball is At and Goal is Near or Ball is Far then Dash Low", "a");
  const RuleSet b = parse_rules("if (Ball is At and Goal is Near) or Ball is Far then Dash Low", "b");
  EXPECT_EQ(a, b);
  const auto& p = a.rules[0].premises;
  EXPECT_EQ(p[0].next, Connector::And);
  EXPECT_EQ(p[1].next, Connector::Or);
  EXPECT_EQ(p[2].next, Connector::And);  // the last connector is unused and kept as And
}

TEST(RuleText, WordsAreCaseInsensitiveAndCommentsIgnored) {
  const RuleSet a = parse_rules("# comment\nIF BALL IS NOT VERYNEAR # here too\nTHEN DRIBBLE LOW\n", "a");
  const RuleSet b = parse_rules("if Ball is not VeryNear then Dribble Low", "b");
  EXPECT_EQ(a, b);
}

TEST(RuleText, PowerAliasesOfTheRoboCupRuleSetPrintCanonically) {
  const RuleSet rs = parse_rules(
      "if Ball is At then Kick VerySoft if Ball is At then Dash Soft "
      "if Ball is At then Dribble SlightlyHard if Ball is At then Dribble Hard",
      "aliases");
  EXPECT_EQ(rs.rules[0].consequent.power, Power::VeryLow);
  EXPECT_EQ(rs.rules[1].consequent.power, Power::Low);
  EXPECT_EQ(rs.rules[2].consequent.power, Power::SlightlyHigh);
  EXPECT_EQ(rs.rules[3].consequent.power, Power::High);
  EXPECT_EQ(to_text(rs.rules[0]), "if Ball is At then Kick VeryLow\n");
}

TEST(RuleText, LoadsTheThesisRoboCupRuleSet) {
  const RuleSet rs = load_rules(kAsPrinted + "thesis-robocup.as-printed");
  ASSERT_EQ(rs.rules.size(), 5u);
  EXPECT_EQ(rs.rules[0].premises.size(), 10u);
  EXPECT_EQ(rs.rules[0].consequent, (Consequent{Action::Kick, std::nullopt, Power::VeryLow}));
  EXPECT_EQ(rs.rules[1].consequent, (Consequent{Action::GoToBall, std::nullopt, Power::SlightlyHigh}));
  EXPECT_EQ(rs.rules[3].premises.size(), 9u);
  EXPECT_EQ(rs.rules[4].consequent, (Consequent{Action::Dribble, std::nullopt, Power::High}));
}

TEST(RuleText, LoadsTheThesisSimpleSoccerRuleSet) {
  const RuleSet rs = load_rules(kAsPrinted + "thesis-simplesoccer.as-printed");
  ASSERT_EQ(rs.rules.size(), 10u);
  EXPECT_EQ(rs.rules[0].premises, (std::vector<Premise>{{Object::Ball, true, Term::Near}}));
  EXPECT_EQ(rs.rules[1].premises.size(), 12u);
  EXPECT_EQ(rs.rules[5].consequent, (Consequent{Action::Turn, Direction::SlightlyLeft, std::nullopt}));
  EXPECT_EQ(rs.rules[9].consequent, (Consequent{Action::RunTowardBall, std::nullopt, Power::VeryHigh}));
}

TEST(RuleText, ThesisRuleSetsRoundTrip) {
  for (const char* name : {"thesis-robocup", "thesis-simplesoccer"}) {
    const RuleSet rs = load_rules(kAsPrinted + name + ".as-printed");
    EXPECT_EQ(parse_rules(to_text(rs), "printed"), rs) << name;
    // The shipped rule files are these rule sets, in the printer's layout.
    EXPECT_EQ(load_rules(kRulesets + name + ".rules"), rs) << name;
  }
}

TEST(RuleText, PrintsInTheThesisLayout) {
  const RuleSet rs =
      parse_rules("if Goal is VeryNear or Goal is At and Goal is VeryRight then Kick Low", "x");
  EXPECT_EQ(to_text(rs), "if Goal is VeryNear or\n   (Goal is At and Goal is VeryRight)\nthen Kick Low\n");
}

TEST(RuleText, RandomChromosomesRoundTripInBothModes) {
  for (Mode mode : {Mode::Emulation, Mode::Native}) {
    const SkillSet skills = SkillSet::full(mode);
    const ga::Alphabet alphabet(skills);
    ga::Rng rng(7);
    for (int i = 0; i < 300; ++i) {
      const RuleSet rs = ga::decode(ga::random_chromosome(rng, alphabet, 64));
      const std::string text = to_text(rs);
      EXPECT_EQ(parse_rules(text, "printed", skills), rs) << text;
    }
  }
}

void expect_error(const std::string& text, int line, int column, const std::string& fragment,
                  const SkillSet& skills = SkillSet::full()) {
  try {
    parse_rules(text, "my.rules", skills);
    FAIL() << "no error for: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find("my.rules:" + std::to_string(line) + ":" + std::to_string(column) + ": "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(RuleText, ErrorsNameFileLineColumnAndWhatWasExpected) {
  expect_error("if Ball is Nier then Dash Low", 1, 12, "expected a distance set");
  expect_error("if Ball is Near\n  then\n", 3, 1, "expected an action");
  expect_error("if Ball is Near Dash Low", 1, 17, "expected 'and', 'or' or 'then'");
  expect_error("if Ball Near then Dash Low", 1, 9, "expected 'is'");
  expect_error("Ball is Near then Dash Low", 1, 1, "expected 'if'");
  expect_error("if Ballz is Near then Dash Low", 1, 4, "expected a premise object");
  expect_error("if (Ball is Near or Ball is Far) then Dash Low", 1, 18, "'or' inside parentheses");
  expect_error("if (Ball is Near then Dash Low", 1, 18, "expected 'and' or ')'");
  expect_error("if Goal is Visible then Dash Low", 1, 12, "only the Ball");
  expect_error("if Ball is Near then Turn Low", 1, 22, "Turn needs a direction");
  expect_error("if Ball is Near then DoNothing Low", 1, 22, "DoNothing takes no power");
}

TEST(RuleText, SkillSetDecidesWhichWordsAreAllowed) {
  const SkillSet ch4 = SkillSet::chapter4();
  expect_error("if Ball is Near then Hunt", 1, 22, "Hunt is not in this skill set", ch4);
  expect_error("if Ball is Visible then Dash Low", 1, 12, "Visible premise is not in", ch4);
  expect_error("if Ball is Near then Turn TowardBall", 1, 27, "TowardBall", ch4);
  expect_error("if Ball is Near then Dash Low", 1, 22, "Dash needs a direction in native",
               SkillSet::full(Mode::Native));
  expect_error("if Ball is Near then Dash Left Low", 1, 22, "Dash takes no direction", ch4);
  EXPECT_NO_THROW(parse_rules("if Ball is Near then Dash Left Low", "x", SkillSet::full(Mode::Native)));
}

// Hostile rule files get located errors, never a crash or unbounded memory.
TEST(RuleText, DeepParenthesesAreALocatedError) {
  const int n = 30000;  // deep enough to overflow the stack of an unbounded reader
  const std::string text =
      "if " + std::string(n, '(') + "Ball is Near" + std::string(n, ')') + " then Dash Low";
  try {
    parse_rules(text, "deep.rules");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.rules:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nested deeper than 100"), std::string::npos) << e.what();
  }
  const std::string ok =
      "if " + std::string(100, '(') + "Ball is Near" + std::string(100, ')') + " then Dash Low";
  EXPECT_NO_THROW(parse_rules(ok, "ok.rules"));
}

TEST(RuleText, ErrorsShowTokensEscapedAndShort) {
  const auto error = [](const std::string& text) {
    return test_support::error_of([&] { parse_rules(text, "bytes.rules"); });
  };
  const std::string control = error("if Ball is \x1b[2J then Dash Low");
  EXPECT_EQ(control.find('\x1b'), std::string::npos);
  EXPECT_NE(control.find("got '\\x1b'"), std::string::npos) << control;
  const std::string huge = error("if Ball is " + std::string(5 << 20, 'y') + " then Dash Low");
  EXPECT_LT(huge.size(), 400u) << huge.substr(0, 400);
  EXPECT_NE(huge.find("more bytes]"), std::string::npos) << huge.substr(0, 400);
}

TEST(RuleText, EndlessAndHugeFilesAreRefused) {
  const auto error = [](const std::string& path) {
    return test_support::error_of([&] { load_rules(path); });
  };
  EXPECT_NE(error("/dev/zero").find("/dev/zero: rule set file is not a regular file"), std::string::npos);
  const std::string huge =
      std::filesystem::temp_directory_path() / ("huge-" + std::to_string(::getpid()) + ".rules");
  std::ofstream(huge) << std::string((16 << 20) + 1, ' ');
  EXPECT_NE(error(huge).find("rule set file larger than 16777216 bytes"), std::string::npos) << error(huge);
  std::filesystem::remove(huge);
}

TEST(RuleText, RuleSetsPastThePlayersLimitAreALocatedError) {
  std::string text;
  for (int r = 0; r < 3300; ++r) {  // 3300 rules of 20 premises: past 65535
    text += "if Ball is Near";
    for (int k = 1; k < 20; ++k) text += " and Goal is Far";
    text += " then Dash Low\n";
  }
  try {
    parse_rules(text, "long.rules");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("long.rules:3277:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("past 65535 premises"), std::string::npos) << e.what();
  }
}

TEST(RuleText, MissingFileIsAClearError) {
  try {
    load_rules("no-such-dir/none.rules");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-dir/none.rules: cannot open"), std::string::npos);
  }
}

}  // namespace

namespace {

TEST(RuleText, GarbageNeverCrashesTheReader) {
  // Random bytes and random soups of the language's own words: either a rule set or a
  // ParseError, never anything else.
  const std::vector<std::string> words{"if",   "then", "and",  "or",   "not", "is",     "(",
                                       ")",    "Ball", "Goal", "Near", "Far", "Left",   "Turn",
                                       "Kick", "Low",  "Hunt", "#",    "\n",  "Visible"};
  ga::Rng rng(17);
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    const int n = ga::uniform_int(rng, 0, 30);
    for (int k = 0; k < n; ++k) {
      if (i % 2)
        text += static_cast<char>(ga::uniform_int(rng, 0, 255));
      else
        text += words[ga::uniform_below(rng, words.size())] + " ";
    }
    try {
      const brain::RuleSet rs = brain::parse_rules(text, "fuzz");
      EXPECT_EQ(brain::parse_rules(brain::to_text(rs), "again"), rs);
    } catch (const brain::ParseError&) {
    }
  }
}

}  // namespace
