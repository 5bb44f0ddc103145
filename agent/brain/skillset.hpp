// A skill set: which words a player's rules may use (thesis 6.3, 6.5.4, Table 13).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "brain/rule.hpp"
#include "brain/vocabulary.hpp"

namespace brain {

struct SkillSet {
  Mode mode = Mode::Emulation;
  std::array<bool, kActionCount> actions{};  // indexed by Action
  bool visible_premise = false;              // "Ball is [not] Visible" (thesis 6.5.4)
  bool toward_directions = false;            // TowardBall / TowardGoal consequents (thesis 6.3)
  bool opponent_premise = false;             // "Opponent is Near" ...: the nearest opponent seen
  friend bool operator==(const SkillSet&, const SkillSet&) = default;

  bool allows(Action a) const { return actions[static_cast<std::size_t>(a)]; }
  bool allows(Term t) const { return t != Term::Visible || visible_premise; }
  bool allows(Object o) const { return o != Object::Opponent || opponent_premise; }
  bool allows(Direction d) const { return direction_set(d).has_value() || toward_directions; }

  // Every word of the language in the given mode; what rule files are read with by default.
  static SkillSet full(Mode mode = Mode::Emulation);
  // The skill set of thesis chapter 4: the ten actions of Table 2, emulation mode.
  static SkillSet chapter4();
};

// Why `rule` cannot be played with `skills`, or empty when it can.
std::string violation(const Rule& rule, const SkillSet& skills);
std::string violation(const Consequent& consequent, const SkillSet& skills);

class ConfigNode;
}  // namespace brain
namespace YAML {
class Emitter;
}  // namespace YAML
namespace brain {

// Reads a skill set from YAML text; errors name `source`, the key and its line.
SkillSet parse_skillset(std::string_view yaml, const std::string& source);
// Reads the skill-set keys (mode, actions, visible_premise, toward_directions,
// opponent_premise) of a mapping that may hold other keys too.
SkillSet read_skillset(const ConfigNode& node);
// Sets the flags (visible_premise, toward_directions, opponent_premise) the mapping gives, leaving
// the rest of `skills` as it is (an experiment that changes its base's skill set).
void read_skillset_flags(const ConfigNode& node, SkillSet& skills);
inline const std::vector<std::string> kSkillSetKeys{"mode", "actions", "visible_premise", "toward_directions",
                                                    "opponent_premise"};
// The skill-set keys as YAML that read_skillset takes back, each line led by `indent`; and the
// same keys as entries of a mapping the emitter has open (a profile, an experiment's player).
// opponent_premise is written only when set, so that files of the thesis's skill sets stay as
// they were.
std::string skillset_yaml(const SkillSet& skills, const std::string& indent);
void emit_skillset(YAML::Emitter& out, const SkillSet& skills);

}  // namespace brain
