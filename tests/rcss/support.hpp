// The thesis's RoboCup rule set and engine, for session and network tests.
#pragma once

#include <string>

#include "brain/engine.hpp"
#include "brain/rule_text.hpp"
#include "support/source_path.hpp"

namespace rcss_test {

inline const brain::Engine& thesis_engine() {
  static const brain::RuleSet rules =
      brain::load_rules(test_support::source_path("rulesets/thesis-robocup.rules"));
  static const brain::Engine engine(rules, brain::default_membership(brain::Environment::RoboCup));
  return engine;
}

inline bool is_body_command(const std::string& c) {
  for (const char* h : {"(turn ", "(dash ", "(kick ", "(move ", "(catch ", "(tackle "})
    if (c.rfind(h, 0) == 0) return true;
  return false;
}

}  // namespace rcss_test
