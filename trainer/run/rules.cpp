#include "run/rules.hpp"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "brain/engine.hpp"
#include "brain/fll.hpp"
#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"

namespace run {
namespace {

brain::SkillSet skills_of(const RulesOptions& o) {
  if (o.skillset.empty())
    return brain::SkillSet::full(o.native ? brain::Mode::Native : brain::Mode::Emulation);
  return brain::parse_skillset(brain::read_text_file(o.skillset, "skill set file"), o.skillset);
}

brain::Membership membership_of(const RulesOptions& o, const profile::Profile& p) {
  if (!o.membership.empty()) return brain::load_membership(o.membership);
  return p.membership_in(o.robocup ? brain::Environment::RoboCup : brain::Environment::SimpleSoccer);
}

// "distance,direction" or "none".
void read_object(const std::string& text, const char* what, bool& visible, double& distance,
                 double& direction) {
  visible = false;
  if (text.empty() || text == "none") return;
  std::istringstream in(text);
  char comma = 0;
  if (!(in >> distance >> comma >> direction) || comma != ',' || !(in >> std::ws).eof())
    throw std::runtime_error(std::string("--") + what + ": expected DISTANCE,DIRECTION or none, got '" +
                             text + "'");
  visible = true;
}

}  // namespace

int run_rules(const RulesOptions& o) {
  profile::Profile fallback;
  fallback.skills = skills_of(o);
  const profile::RuleFile file = profile::load_rule_file(o.file, fallback);
  const bool skills_given = !o.skillset.empty() || o.native;
  // A skill set given on the command line must fit the rules too, whatever the profile says.
  if (file.has_profile && skills_given) brain::load_rules(o.file, fallback.skills);
  const brain::RuleSet& rules = file.rules;
  if (o.action == "print") {
    std::cout << profile::to_text(file);
    return 0;
  }
  brain::EngineOptions options = file.profile.engine();
  if (skills_given) options.mode = fallback.skills.mode;
  const brain::Membership membership = membership_of(o, file.profile);
  if (o.action == "fll") {
    std::cout << brain::to_fll(rules, membership, options);
    return 0;
  }
  // decide
  brain::Percept p;
  read_object(o.ball, "ball", p.ball_visible, p.ball_distance, p.ball_direction);
  read_object(o.goal, "goal", p.goal_visible, p.goal_distance, p.goal_direction);
  read_object(o.opponent, "opponent", p.opponent_visible, p.opponent_distance, p.opponent_direction);
  const brain::Engine engine(rules, membership, options);
  for (const brain::ActionOutput& a : engine.evaluate(p)) {
    std::cout << brain::word(a.action) << " support " << a.support;
    if (a.support > 0 && a.has_direction) std::cout << " direction " << a.direction;
    if (a.support > 0 && a.has_power) std::cout << " power " << a.power;
    std::cout << "\n";
  }
  const brain::Decision d = engine.decide(p);
  if (!d.fired)
    std::cout << "chosen: none (no rule fired; the default action applies)\n";
  else
    std::cout << "chosen: " << brain::word(d.output.action) << " (rule " << d.output.rule + 1 << ")\n";
  return 0;
}

}  // namespace run
