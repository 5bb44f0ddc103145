#include "brain/skillset.hpp"

#include "brain/config_reader.hpp"

namespace brain {

SkillSet SkillSet::full(Mode mode) {
  SkillSet s;
  s.mode = mode;
  s.actions.fill(true);
  s.visible_premise = true;
  s.toward_directions = true;
  s.opponent_premise = true;
  return s;
}

SkillSet SkillSet::chapter4() {
  SkillSet s;
  s.actions.fill(true);
  s.actions[static_cast<std::size_t>(Action::Hunt)] = false;
  s.actions[static_cast<std::size_t>(Action::Shoot)] = false;
  return s;
}

std::string violation(const Consequent& c, const SkillSet& skills) {
  const std::string action(word(c.action));
  if (!skills.allows(c.action)) return "the action " + action + " is not in this skill set";
  if (c.direction && !skills.allows(*c.direction))
    return "the direction " + std::string(word(*c.direction)) + " is not in this skill set";
  const Signature sig = signature(c.action, skills.mode);
  const char* mode = skills.mode == Mode::Native ? "native" : "RoboCup-emulation";
  if (sig.direction != c.direction.has_value())
    return action + (sig.direction ? " needs a direction" : " takes no direction") + " in " + mode + " mode";
  if (sig.power != c.power.has_value())
    return action + (sig.power ? " needs a power" : " takes no power") + " in " + mode + " mode";
  return {};
}

std::string violation(const Rule& rule, const SkillSet& skills) {
  if (rule.premises.empty()) return "a rule needs at least one premise";
  for (const Premise& p : rule.premises) {
    if (p.term == Term::Visible && p.object != Object::Ball) return "only the Ball can be Visible";
    if (!skills.allows(p.term)) return "the Visible premise is not in this skill set";
    if (!skills.allows(p.object)) return "the Opponent premise is not in this skill set";
  }
  return violation(rule.consequent, skills);
}

SkillSet parse_skillset(std::string_view yaml, const std::string& source) {
  const ConfigNode root = ConfigNode::parse(yaml, source);
  root.only_keys(kSkillSetKeys);
  return read_skillset(root);
}

void emit_skillset(YAML::Emitter& out, const SkillSet& s) {
  out << YAML::Key << "mode" << YAML::Value << (s.mode == Mode::Native ? "native" : "emulation");
  out << YAML::Key << "actions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int a = 0; a < kActionCount; ++a)
    if (s.allows(static_cast<Action>(a))) out << std::string(word(static_cast<Action>(a)));
  out << YAML::EndSeq;
  out << YAML::Key << "visible_premise" << YAML::Value << s.visible_premise;
  out << YAML::Key << "toward_directions" << YAML::Value << s.toward_directions;
  if (s.opponent_premise) out << YAML::Key << "opponent_premise" << YAML::Value << true;
}

std::string skillset_yaml(const SkillSet& s, const std::string& indent) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  emit_skillset(out, s);
  out << YAML::EndMap;
  return emitted_text(out, indent);
}

SkillSet read_skillset(const ConfigNode& root) {
  SkillSet s;
  const ConfigNode mode = root["mode"];
  const std::string m = mode.text();
  if (m == "emulation")
    s.mode = Mode::Emulation;
  else if (m == "native")
    s.mode = Mode::Native;
  else
    mode.fail("expected 'emulation' or 'native', got '" + m + "'");
  const ConfigNode actions = root["actions"];
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const ConfigNode a = actions.at(i);
    auto action = parse_action(a.text());
    if (!action) a.fail("unknown action '" + a.text() + "'");
    s.actions[static_cast<std::size_t>(*action)] = true;
  }
  if (actions.size() == 0) actions.fail("a skill set needs at least one action");
  read_skillset_flags(root, s);
  return s;
}

void read_skillset_flags(const ConfigNode& node, SkillSet& s) {
  if (node.has("visible_premise")) s.visible_premise = node["visible_premise"].boolean();
  if (node.has("toward_directions")) s.toward_directions = node["toward_directions"].boolean();
  if (node.has("opponent_premise")) s.opponent_premise = node["opponent_premise"].boolean();
}

}  // namespace brain
