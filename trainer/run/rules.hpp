// `trainer rules print|fll|decide FILE`: read a rule set, print it canonically, export it to
// fuzzylite's FLL, or show what it decides for one percept.
#pragma once

#include <string>

namespace run {

struct RulesOptions {
  std::string action;  // print, fll or decide
  std::string file;
  std::string skillset;  // YAML skill set; empty: every word, in the mode below
  bool native = false;
  std::string membership;  // YAML membership functions; empty: the shipped defaults
  bool robocup = false;    // default membership for RoboCup (metres) instead of SimpleSoccer
  std::string ball, goal;  // for decide: "DISTANCE,DIRECTION" or "none"
};

int run_rules(const RulesOptions& options);

}  // namespace run
