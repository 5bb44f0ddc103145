// A rule file: the rule set with the player it was evolved as, in one file a user can copy
// alone. Its head is comment lines (where the rule set came from), then the player profile as
// lines that start with "#|" and hold YAML (profile/profile.hpp), then the rules:
//
//   # best of trial-05 of experiment table5, seed 1
//   #| profile: 1
//   #| mode: emulation
//   ...
//   #| membership: default
//
//   if Ball is At then KickTowardGoal High
//
// The rule reader takes "#|" lines as comments, so a file with a profile reads anywhere a
// rule file does. A file without one plays as Profile{} says.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "brain/rule.hpp"
#include "profile/profile.hpp"

namespace profile {

struct RuleFile {
  std::vector<std::string> header;  // the leading comment lines, as written ("# ...")
  bool has_profile = false;
  Profile profile;  // the file's own, or the fallback it was read with
  brain::RuleSet rules;
};

// Reads a rule file; without a profile of its own it plays as `fallback`. The rules must fit
// the profile's skill set. Errors name the source, line and column; a membership file the
// profile names is relative to the rule file's folder.
RuleFile parse_rule_file(std::string_view text, const std::string& source, const Profile& fallback = {});
RuleFile load_rule_file(const std::string& path, const Profile& fallback = {});

// The file as parse_rule_file reads it back: header, profile (when it has one), a blank line
// and the rules.
std::string to_text(const RuleFile& file);

// The header lines without their "# ": provenance for logs.
std::vector<std::string> header_text(const RuleFile& file);

}  // namespace profile
