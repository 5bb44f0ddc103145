#include "brain/engine.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace brain {
namespace {

// Unique (action, output variable, set) triples are bounded by the vocabulary, not by the
// length of the rule set, so scratch space can live on the stack.
constexpr int kMaxContributions = kActionCount * (kConsequentDirectionCount + kPowerCount);

int literal_index(Object o, Term t, bool negated) {
  return ((static_cast<int>(o) * kTermCount) + static_cast<int>(t)) * 2 + (negated ? 1 : 0);
}

// fuzzylite 6 compares with an absolute tolerance of 1e-6 (fl::fuzzylite::macheps).
constexpr double kFuzzyliteEpsilon = 1e-6;

}  // namespace

struct Engine::Scratch {
  std::array<double, kLiteralCount> literal;
  std::array<double, kMaxContributions> alpha;
  std::array<double, kActionCount> support;
  std::array<int, kActionCount> first_rule;
  int best_rule = -1;
  double best = 0;
};

Engine::Engine(const RuleSet& rules, const Membership& membership, EngineOptions options)
    : membership_(membership), options_(options) {
  if (options_.resolution < 1) throw std::invalid_argument("engine: resolution must be >= 1");
  // Contributions are grouped by slot and output variable, so compile in two passes: find the
  // slots and their sets first, then lay the contributions out contiguously.
  std::array<std::array<bool, kConsequentDirectionCount>, kActionCount> uses_direction{};
  std::array<std::array<bool, kPowerCount>, kActionCount> uses_power{};
  std::array<int, kActionCount> slot_of;
  slot_of.fill(-1);
  for (const Rule& rule : rules.rules) {
    const auto a = static_cast<std::size_t>(rule.consequent.action);
    if (slot_of[a] < 0) {
      slot_of[a] = static_cast<int>(slots_.size());
      slots_.push_back({rule.consequent.action, {}, {}});
    }
    const Signature sig = signature(rule.consequent.action, options_.mode);
    if (sig.direction && rule.consequent.direction)
      uses_direction[a][static_cast<std::size_t>(*rule.consequent.direction)] = true;
    if (sig.power && rule.consequent.power)
      uses_power[a][static_cast<std::size_t>(*rule.consequent.power)] = true;
  }
  std::array<std::array<int, kConsequentDirectionCount>, kActionCount> direction_index{};
  std::array<std::array<int, kPowerCount>, kActionCount> power_index{};
  for (ActionSlot& slot : slots_) {
    const auto a = static_cast<std::size_t>(slot.action);
    slot.direction.first = static_cast<std::uint16_t>(contributions_.size());
    for (std::size_t d = 0; d < kConsequentDirectionCount; ++d) {
      direction_index[a][d] = static_cast<int>(contributions_.size());
      if (uses_direction[a][d]) contributions_.push_back({static_cast<std::uint8_t>(d)});
    }
    slot.direction.end = static_cast<std::uint16_t>(contributions_.size());
    slot.power.first = slot.direction.end;
    for (std::size_t p = 0; p < kPowerCount; ++p) {
      power_index[a][p] = static_cast<int>(contributions_.size());
      if (uses_power[a][p]) contributions_.push_back({static_cast<std::uint8_t>(p)});
    }
    slot.power.end = static_cast<std::uint16_t>(contributions_.size());
  }

  for (std::size_t r = 0; r < rules.rules.size(); ++r) {
    const Rule& rule = rules.rules[r];
    if (rule.premises.empty())
      throw std::invalid_argument("engine: rule " + std::to_string(r + 1) + " has no premise");
    const Consequent& c = rule.consequent;
    const auto a = static_cast<std::size_t>(c.action);
    const Signature sig = signature(c.action, options_.mode);
    if (sig.direction != c.direction.has_value() || sig.power != c.power.has_value())
      throw std::invalid_argument("engine: rule " + std::to_string(r + 1) +
                                  " does not fit the engine's mode");
    CompiledRule cr{};
    cr.first = static_cast<std::uint16_t>(premises_.size());
    for (std::size_t i = 0; i < rule.premises.size(); ++i) {
      const Premise& p = rule.premises[i];
      const bool ends = p.next == Connector::Or || i + 1 == rule.premises.size();
      premises_.push_back(
          static_cast<std::uint8_t>(literal_index(p.object, p.term, p.negated) | (ends ? kEndsGroup : 0)));
      used_terms_[static_cast<std::size_t>(p.object)] |= 1u << static_cast<int>(p.term);
    }
    cr.end = static_cast<std::uint16_t>(premises_.size());
    cr.slot = static_cast<std::uint8_t>(slot_of[a]);
    cr.direction_contribution =
        c.direction ? static_cast<std::int16_t>(direction_index[a][static_cast<std::size_t>(*c.direction)])
                    : -1;
    cr.power_contribution =
        c.power ? static_cast<std::int16_t>(power_index[a][static_cast<std::size_t>(*c.power)]) : -1;
    if (c.direction == Direction::TowardBall) cr.needs |= 1;
    if (c.direction == Direction::TowardGoal) cr.needs |= 2;
    rules_.push_back(cr);
  }
  if (premises_.size() > kMaxPremises)
    throw std::invalid_argument("engine: rule set too long: " + std::to_string(premises_.size()) +
                                " premises, at most " + std::to_string(kMaxPremises));
}

void Engine::fuzzify(const Percept& p, double* literal) const {
  const bool visible[kObjectCount] = {p.ball_visible, p.goal_visible, p.opponent_visible};
  const double distance[kObjectCount] = {p.ball_distance, p.goal_distance, p.opponent_distance};
  const double direction[kObjectCount] = {p.ball_direction, p.goal_direction, p.opponent_direction};
  const double unseen_not = options_.unseen == Unseen::Complement ? 1.0 : 0.0;
  for (int o = 0; o < kObjectCount; ++o) {
    double* lit = literal + o * kTermCount * 2;
    const double dist = membership_.distance.clamp(distance[o]);
    const double dir = membership_.direction.clamp(direction[o]);
    for (std::uint32_t bits = used_terms_[static_cast<std::size_t>(o)]; bits; bits &= bits - 1) {
      const int t = std::countr_zero(bits);
      const auto term = static_cast<Term>(t);
      double mu;
      if (term == Term::Visible) {
        mu = visible[o] ? 1.0 : 0.0;
        lit[2 * t] = mu;
        lit[2 * t + 1] = 1.0 - mu;
        continue;
      }
      if (!visible[o]) {
        lit[2 * t] = 0.0;
        lit[2 * t + 1] = unseen_not;
        continue;
      }
      mu = membership_.set(term)(is_distance(term) ? dist : dir);
      lit[2 * t] = mu;
      lit[2 * t + 1] = 1.0 - mu;
    }
  }
}

void Engine::fire(const Percept& p, Scratch& s) const {
  fuzzify(p, s.literal.data());
  std::fill_n(s.alpha.begin(), contributions_.size(), 0.0);
  std::fill_n(s.support.begin(), slots_.size(), 0.0);
  std::fill_n(s.first_rule.begin(), slots_.size(), -1);
  const bool last_wins = options_.ties == TieBreak::LastRule;
  const std::uint8_t seen = static_cast<std::uint8_t>((p.ball_visible ? 1 : 0) | (p.goal_visible ? 2 : 0));
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const CompiledRule& rule = rules_[r];
    if ((rule.needs & seen) != rule.needs) continue;
    double truth = 0.0, group = 1.0;
    for (std::uint16_t i = rule.first; i < rule.end; ++i) {
      const std::uint8_t code = premises_[i];
      group = std::min(group, s.literal[code & 0x7F]);
      if (code & kEndsGroup) {
        truth = std::max(truth, group);
        group = 1.0;
      }
    }
    if (truth <= 0.0) continue;
    if (rule.direction_contribution >= 0)
      s.alpha[rule.direction_contribution] = std::max(s.alpha[rule.direction_contribution], truth);
    if (rule.power_contribution >= 0)
      s.alpha[rule.power_contribution] = std::max(s.alpha[rule.power_contribution], truth);
    if (truth > s.support[rule.slot]) {
      s.support[rule.slot] = truth;
      s.first_rule[rule.slot] = static_cast<int>(r);
    }
    if (truth > s.best || (last_wins && truth == s.best)) {
      s.best = truth;
      s.best_rule = static_cast<int>(r);
    }
  }
}

Trapezoid Engine::direction_set(const Percept& p, std::uint8_t set) const {
  if (set < kDirectionCount) return membership_.direction_sets[set];
  const double centre =
      set == static_cast<std::uint8_t>(Direction::TowardBall) ? p.ball_direction : p.goal_direction;
  const double w = membership_.toward_half_width;
  return {centre - w, centre, centre, centre + w};
}

double Engine::analytic_mom(const Percept& p, const Scratch& s, const Output& out, bool direction) const {
  const Universe& u = direction ? membership_.direction : membership_.power;
  double height = 0;
  for (std::uint16_t i = out.first; i < out.end; ++i) height = std::max(height, s.alpha[i]);
  // The maximal set is the union of the cuts, at that height, of the sets clipped there.
  std::array<Interval, kConsequentDirectionCount> cuts;
  std::size_t n = 0;
  for (std::uint16_t i = out.first; i < out.end; ++i) {
    if (s.alpha[i] != height) continue;
    const std::uint8_t set = contributions_[i].set;
    const Trapezoid t = direction ? direction_set(p, set) : membership_.power_sets[set];
    Interval c = t.cut(height);
    c.lo = u.clamp(c.lo);
    c.hi = u.clamp(c.hi);
    std::size_t j = n++;
    for (; j > 0 && cuts[j - 1].lo > c.lo; --j) cuts[j] = cuts[j - 1];  // insertion sort
    cuts[j] = c;
  }
  double length = 0, moment = 0, points = 0, point_sum = 0;
  for (std::size_t i = 0; i < n;) {
    Interval merged = cuts[i++];
    while (i < n && cuts[i].lo <= merged.hi) merged.hi = std::max(merged.hi, cuts[i++].hi);
    const double len = merged.hi - merged.lo;
    length += len;
    moment += len * 0.5 * (merged.lo + merged.hi);
    points += 1;
    point_sum += 0.5 * (merged.lo + merged.hi);
  }
  return length > 0 ? moment / length : point_sum / points;
}

double Engine::sampled_mom(const Percept& p, const Scratch& s, const Output& out, bool direction) const {
  const Universe& u = direction ? membership_.direction : membership_.power;
  const int resolution = options_.resolution;
  const double dx = (u.max - u.min) / resolution;
  double ymax = -1.0, smallest = u.min, largest = u.max;
  bool same_plateau = false;
  for (int i = 0; i < resolution; ++i) {
    const double x = u.min + (i + 0.5) * dx;
    double y = 0;
    for (std::uint16_t k = out.first; k < out.end; ++k) {
      const std::uint8_t set = contributions_[k].set;
      const Trapezoid t = direction ? direction_set(p, set) : membership_.power_sets[set];
      y = std::max(y, std::min(s.alpha[k], t(x)));
    }
    if (y > ymax && std::abs(y - ymax) >= kFuzzyliteEpsilon) {
      ymax = y;
      smallest = largest = x;
      same_plateau = true;
    } else if (same_plateau && std::abs(y - ymax) < kFuzzyliteEpsilon) {
      largest = x;
    } else if (y < ymax && std::abs(y - ymax) >= kFuzzyliteEpsilon) {
      same_plateau = false;
    }
  }
  return 0.5 * (smallest + largest);
}

double Engine::defuzzify(const Percept& p, const Scratch& s, const Output& out, bool direction) const {
  return options_.defuzzifier == Defuzzifier::MeanOfMaximum ? analytic_mom(p, s, out, direction)
                                                            : sampled_mom(p, s, out, direction);
}

ActionOutput Engine::output(const Percept& p, const Scratch& s, int slot) const {
  const ActionSlot& a = slots_[static_cast<std::size_t>(slot)];
  ActionOutput o;
  o.action = a.action;
  o.support = s.support[static_cast<std::size_t>(slot)];
  o.rule = s.first_rule[static_cast<std::size_t>(slot)];
  if (o.support <= 0) return o;
  if (a.direction.end > a.direction.first) {
    o.has_direction = true;
    o.direction = defuzzify(p, s, a.direction, true);
  }
  if (a.power.end > a.power.first) {
    o.has_power = true;
    o.power = defuzzify(p, s, a.power, false);
  }
  return o;
}

Decision Engine::decide(const Percept& percept) const {
  Scratch s;
  fire(percept, s);
  Decision d;
  if (s.best_rule < 0) return d;
  d.fired = true;
  d.output = output(percept, s, rules_[static_cast<std::size_t>(s.best_rule)].slot);
  return d;
}

std::vector<ActionOutput> Engine::evaluate(const Percept& percept) const {
  Scratch s;
  fire(percept, s);
  std::vector<ActionOutput> out;
  for (std::size_t i = 0; i < slots_.size(); ++i) out.push_back(output(percept, s, static_cast<int>(i)));
  return out;
}

}  // namespace brain
