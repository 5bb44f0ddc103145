// `trainer rules print|fll|decide FILE`: read a rule file, print it canonically (header, player
// profile, rules), export it to fuzzylite's FLL, or show what it decides for one percept. The
// file's profile gives the skill set, membership functions and engine options; the options
// below override it.
#pragma once

#include <string>

namespace run {

struct RulesOptions {
  std::string action;  // print, fll or decide
  std::string file;
  std::string skillset;  // YAML skill set; empty: the profile's, else every word, in the mode below
  bool native = false;
  std::string membership;            // YAML membership functions; empty: the profile's
  bool robocup = false;              // default membership for RoboCup (metres) instead of SimpleSoccer
  std::string ball, goal, opponent;  // for decide: "DISTANCE,DIRECTION" or "none"
};

int run_rules(const RulesOptions& options);

}  // namespace run
