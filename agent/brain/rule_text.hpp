// The human-readable rule format, in the thesis's own words (thesis 4.5, 4.7.6):
//
//   if Ball is Near and Goal is not Far then KickTowardGoal Low
//
//   if Goal is VeryNear or
//      (Goal is At and Goal is VeryRight)
//   then Kick VeryLow
//
// Words are case-insensitive, line breaks are free, '#' starts a comment. AND binds tighter
// than OR; parentheses may group premises joined by AND (they are only layout, since a rule
// is a flat chromosome fragment). A consequent is an action, then a direction and/or a power
// as its signature in the skill set's mode requires.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "brain/rule.hpp"
#include "brain/skillset.hpp"

namespace brain {

// Rule files larger than this are refused (a rule set at the premise limit takes about 2 MB).
inline constexpr std::size_t kMaxRuleFileBytes = 16 << 20;

class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& source, int line, int column, const std::string& message);
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_;
  int column_;
};

RuleSet parse_rules(std::string_view text, const std::string& source,
                    const SkillSet& skills = SkillSet::full());
RuleSet load_rules(const std::string& path, const SkillSet& skills = SkillSet::full());

std::string to_text(const Premise& premise);        // "Ball is not Near"
std::string to_text(const Consequent& consequent);  // "Turn SlightlyLeft"
std::string to_text(const Rule& rule);              // one block, thesis layout
std::string to_text(const RuleSet& rules);          // blocks separated by blank lines

}  // namespace brain
