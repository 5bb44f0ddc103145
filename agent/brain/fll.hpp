// Export to fuzzylite's FuzzyLite Language (FLL) and data format (FLD), so that a rule set can be
// opened in fuzzylite's tools and our engine compared with fuzzylite's.
//
// The engine is written as fuzzylite 6 can evaluate it exactly:
//   - inputs ball_distance, ball_direction, ball_visible, goal_distance, goal_direction,
//     goal_visible; a premise about a seen object is ANDed with "<object>_visible is yes" so
//     that an unseen object gives the same truth as in our engine (see engine.hpp);
//   - per action A, a rule block "A_support" with activation Highest 1 and an output A_support
//     (a Ramp 0..1 defuzzified by WeightedAverage, that is Tsukamoto), whose value is the
//     strongest truth among A's rules: the action's support;
//   - one rule block "values" (activation General, implication Minimum) whose outputs A_power
//     and A_direction aggregate by Maximum and defuzzify by MeanOfMaximum at a resolution.
// Action selection by greatest support is then applied to the exported supports.
#pragma once

#include <string>
#include <vector>

#include "brain/engine.hpp"

namespace brain {

// Supports: the export above, which fuzzylite evaluates exactly as our engine decides. Plain: a
// plain Mamdani engine of the same rules for speed comparisons: the "values" block alone, no
// support outputs or blocks, so fuzzylite does no more rule work than the rules themselves.
enum class FllForm { Supports, Plain };

std::string to_fll(const RuleSet& rules, const Membership& membership, const EngineOptions& options,
                   const std::string& name = "rule_set", FllForm form = FllForm::Supports);

// One FLD line of input values, in the order of the FLL inputs.
std::string fld_inputs(const Percept& p);
std::string fld_input_header();

// The FLL output variable names, in export order: for each action of the rule set in order of
// first appearance, A_support (not in the plain form) then (if any) A_direction and A_power.
std::vector<std::string> fll_outputs(const RuleSet& rules, Mode mode, FllForm form = FllForm::Supports);

}  // namespace brain
