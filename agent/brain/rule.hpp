// Rules and rule sets: the phenotype a chromosome decodes to (thesis 4.5, Figures 27-28).
#pragma once

#include <optional>
#include <vector>

#include "brain/vocabulary.hpp"

namespace brain {

// "Ball is not Near": object, qualifier (IS / IS NOT) and a premise set. `next` joins this
// premise to the following one; the last premise's connector is meaningless and kept as And.
struct Premise {
  Object object = Object::Ball;
  bool negated = false;
  Term term = Term::At;
  Connector next = Connector::And;
  friend bool operator==(const Premise&, const Premise&) = default;
};

struct Consequent {
  Action action = Action::DoNothing;
  std::optional<Direction> direction;
  std::optional<Power> power;
  friend bool operator==(const Consequent&, const Consequent&) = default;
};

// Premises read left to right with AND binding tighter than OR (sum of products), as the
// parentheses of the rule sets printed in thesis 4.7.6 show.
struct Rule {
  std::vector<Premise> premises;
  Consequent consequent;
  friend bool operator==(const Rule&, const Rule&) = default;
};

// The most premises a rule set may have in all (the engine indexes them with 16 bits), and the
// deepest nesting of parentheses the rule reader follows.
inline constexpr std::size_t kMaxPremises = 0xFFFF;
inline constexpr int kMaxNesting = 100;

struct RuleSet {
  std::vector<Rule> rules;
  friend bool operator==(const RuleSet&, const RuleSet&) = default;
};

}  // namespace brain
