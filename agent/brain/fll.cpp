#include "brain/fll.hpp"

#include <sstream>

#include "brain/text_io.hpp"

namespace brain {
namespace {

std::string num(double v) { return format_number(v); }

std::string object_name(Object o) {
  std::string n(word(o));
  n[0] = static_cast<char>(n[0] - 'A' + 'a');
  return n;
}

std::string trapezoid(const std::string& name, const Trapezoid& t) {
  return "  term: " + name + " Trapezoid " + num(t.a) + " " + num(t.b) + " " + num(t.c) + " " + num(t.d) +
         "\n";
}

template <std::size_t N, typename Name>
std::string variable(const std::string& kind, const std::string& name, const Universe& u,
                     const std::array<Trapezoid, N>& sets, Name set_name, const std::string& extra) {
  std::string s = kind + ": " + name + "\n  enabled: true\n  range: " + num(u.min) + " " + num(u.max) +
                  "\n  lock-range: " + (kind == "InputVariable" ? "true" : "false") + "\n" + extra;
  for (std::size_t i = 0; i < N; ++i) s += trapezoid(std::string(set_name(i)), sets[i]);
  return s;
}

std::string proposition(const Premise& p, Unseen unseen) {
  const std::string o = object_name(p.object);
  const std::string visible = o + "_visible is yes";
  if (p.term == Term::Visible) return p.negated ? o + "_visible is not yes" : visible;
  const std::string var = o + (is_distance(p.term) ? "_distance" : "_direction");
  const std::string prop = var + (p.negated ? " is not " : " is ") + std::string(word(p.term));
  // An unseen object: 0 for IS; for IS NOT 0 (Unseen::Zero) or 1 (Unseen::Complement).
  if (p.negated && unseen == Unseen::Complement) return "(" + prop + " or " + o + "_visible is not yes)";
  return "(" + prop + " and " + visible + ")";
}

std::string antecedent(const Rule& rule, Unseen unseen) {
  std::string s = "(", group = "(";
  for (std::size_t i = 0; i < rule.premises.size(); ++i) {
    group += proposition(rule.premises[i], unseen);
    const bool ends = rule.premises[i].next == Connector::Or || i + 1 == rule.premises.size();
    if (!ends) {
      group += " and ";
      continue;
    }
    s += group + ")";
    group = "(";
    if (i + 1 < rule.premises.size()) s += " or ";
  }
  s += ")";
  if (rule.consequent.direction == Direction::TowardBall) s += " and ball_visible is yes";
  if (rule.consequent.direction == Direction::TowardGoal) s += " and goal_visible is yes";
  return s;
}

struct Slot {
  Action action;
  bool direction = false, power = false;
};

std::vector<Slot> slots(const RuleSet& rules, Mode mode) {
  std::vector<Slot> out;
  for (const Rule& r : rules.rules) {
    Slot* slot = nullptr;
    for (Slot& s : out)
      if (s.action == r.consequent.action) slot = &s;
    if (!slot) slot = &out.emplace_back(Slot{r.consequent.action});
    const Signature sig = signature(r.consequent.action, mode);
    slot->direction = slot->direction || (sig.direction && r.consequent.direction);
    slot->power = slot->power || (sig.power && r.consequent.power);
  }
  return out;
}

std::string toward_term(const std::string& name, const std::string& input, double w) {
  return "  term: " + name + " Function max(0, 1 - abs(x - " + input + ") / " + num(w) + ")\n";
}

}  // namespace

std::vector<std::string> fll_outputs(const RuleSet& rules, Mode mode, FllForm form) {
  std::vector<std::string> names;
  for (const Slot& s : slots(rules, mode)) {
    const std::string a(word(s.action));
    if (form == FllForm::Supports) names.push_back(a + "_support");
    if (s.direction) names.push_back(a + "_direction");
    if (s.power) names.push_back(a + "_power");
  }
  return names;
}

std::string to_fll(const RuleSet& rules, const Membership& m, const EngineOptions& options,
                   const std::string& name, FllForm form) {
  const bool supports = form == FllForm::Supports;
  std::ostringstream out;
  out << "Engine: " << name << "\n";
  out << (supports ? "description: fuzzy soccer rule set; support of each action = its strongest rule\n"
                   : "description: fuzzy soccer rule set as a plain Mamdani engine (no supports)\n");
  auto term_name = [](int offset) {
    return [offset](std::size_t i) { return word(static_cast<Term>(static_cast<int>(i) + offset)); };
  };
  auto direction_name = [](std::size_t i) { return word(static_cast<Direction>(i)); };
  auto power_name = [](std::size_t i) { return word(static_cast<Power>(i)); };
  for (Object o : {Object::Ball, Object::Goal, Object::Opponent}) {
    const std::string n = object_name(o);
    out << variable("InputVariable", n + "_distance", m.distance, m.distance_sets, term_name(0), "");
    out << variable("InputVariable", n + "_direction", m.direction, m.direction_sets,
                    term_name(kDistanceCount), "");
    out << "InputVariable: " << n << "_visible\n  enabled: true\n  range: 0 1\n"
        << "  lock-range: true\n  term: yes Rectangle 0.5 1.5\n";
  }
  const std::string mom = options.defuzzifier == Defuzzifier::FuzzyliteMeanOfMaximum
                              ? std::to_string(options.resolution)
                              : std::string("100");
  const std::string value_extra = "  aggregation: Maximum\n  defuzzifier: MeanOfMaximum " + mom +
                                  "\n  default: nan\n  lock-previous: false\n";
  for (const Slot& s : slots(rules, options.mode)) {
    const std::string a(word(s.action));
    if (supports)
      out << "OutputVariable: " << a << "_support\n  enabled: true\n  range: 0 1\n"
          << "  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage Automatic\n"
          << "  default: 0\n  lock-previous: false\n  term: fired Ramp 0 1\n";
    if (s.direction) {
      out << variable("OutputVariable", a + "_direction", m.direction, m.direction_sets, direction_name,
                      value_extra);
      out << toward_term("TowardBall", "ball_direction", m.toward_half_width);
      out << toward_term("TowardGoal", "goal_direction", m.toward_half_width);
    }
    if (s.power)
      out << variable("OutputVariable", a + "_power", m.power, m.power_sets, power_name, value_extra);
  }
  const std::string block_head =
      "  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n";
  out << "RuleBlock: values\n" << block_head << "  activation: General\n";
  for (const Rule& r : rules.rules) {
    const Signature sig = signature(r.consequent.action, options.mode);
    const std::string a(word(r.consequent.action));
    std::string then;
    if (sig.direction && r.consequent.direction)
      then += a + "_direction is " + std::string(word(*r.consequent.direction));
    if (sig.power && r.consequent.power)
      then += (then.empty() ? "" : " and ") + a + "_power is " + std::string(word(*r.consequent.power));
    if (!then.empty()) out << "  rule: if " << antecedent(r, options.unseen) << " then " << then << "\n";
  }
  for (const Slot& s : supports ? slots(rules, options.mode) : std::vector<Slot>{}) {
    const std::string a(word(s.action));
    out << "RuleBlock: " << a << "_support\n" << block_head << "  activation: Highest 1\n";
    for (const Rule& r : rules.rules)
      if (r.consequent.action == s.action)
        out << "  rule: if " << antecedent(r, options.unseen) << " then " << a << "_support is fired\n";
  }
  return out.str();
}

std::string fld_input_header() {
  return "ball_distance ball_direction ball_visible goal_distance goal_direction goal_visible "
         "opponent_distance opponent_direction opponent_visible";
}

std::string fld_inputs(const Percept& p) {
  const auto object = [](double distance, double direction, bool visible) {
    return num(distance) + " " + num(direction) + " " + (visible ? "1" : "0");
  };
  return object(p.ball_distance, p.ball_direction, p.ball_visible) + " " +
         object(p.goal_distance, p.goal_direction, p.goal_visible) + " " +
         object(p.opponent_distance, p.opponent_direction, p.opponent_visible);
}

}  // namespace brain
