// Mamdani inference and action selection (thesis 2.3.4, 4.3.2-4.3.6).
//
// fuzzify the percept -> evaluate each rule (IS NOT = 1 - mu, AND = min, OR = max, AND binding
// tighter) -> clip each consequent set at its rule's truth (correlation minimum) -> per action,
// max-aggregate the clipped sets -> defuzzify by mean of maximum -> the action with the
// greatest support (its strongest rule's truth) wins.
//
// Ties: among actions with equal greatest support, the one whose supporting rule comes first
// in the rule set wins. Mean of maximum averages every point where the aggregated set reaches
// its height: over all maximal plateaus, weighted by their lengths (the continuous form of the
// thesis's z = sum z_i / n); when every plateau is a single point, the points are averaged.
// A fuzzylite-6-compatible mode instead samples the universe at `resolution` points and takes
// the middle of the first maximal plateau, exactly as fuzzylite's MeanOfMaximum does.
//
// Unseen objects: an object the player cannot see belongs to no set, so IS gives 0 and IS NOT
// gives 1 (Unseen::Complement, the default: the plain fuzzy reading, and the one under which
// the thesis's chapter 6 players without a default action still moved the ball). The
// alternative, Unseen::Zero, treats such a premise as unknown and gives 0 for IS NOT too, so a
// player that sees nothing fires no rule and falls back on its default action.
// "Ball is Visible" is 1 or 0 and its IS NOT the complement, always. A consequent that steers
// TowardBall or TowardGoal cannot be carried out while that object is unseen, so its rule
// has no support then.
//
// decide() does no heap allocation: the rule set is compiled into flat arrays once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brain/membership.hpp"
#include "brain/rule.hpp"
#include "brain/vocabulary.hpp"
#include "brain/word_table.hpp"

namespace brain {

// The crisp inputs (thesis 4.3.1): distance and direction of the ball and of the player's goal,
// and whether each is visible; and of the nearest opponent seen, for Opponent premises.
// Directions in degrees, negative to the left.
struct Percept {
  bool ball_visible = false;
  double ball_distance = 0;
  double ball_direction = 0;
  bool goal_visible = false;
  double goal_distance = 0;
  double goal_direction = 0;
  bool opponent_visible = false;
  double opponent_distance = 0;
  double opponent_direction = 0;
};

enum class Defuzzifier : std::uint8_t { MeanOfMaximum, FuzzyliteMeanOfMaximum };
enum class Unseen : std::uint8_t { Zero, Complement };
inline constexpr WordTable<Unseen, 2> kUnseenWords{{"zero", "complement"}};
enum class TieBreak : std::uint8_t { FirstRule, LastRule };
inline constexpr WordTable<TieBreak, 2> kTieWords{{"first_rule", "last_rule"}};

struct EngineOptions {
  Mode mode = Mode::Emulation;
  Defuzzifier defuzzifier = Defuzzifier::MeanOfMaximum;
  int resolution = 100;  // samples, for FuzzyliteMeanOfMaximum only
  Unseen unseen = Unseen::Complement;
  TieBreak ties = TieBreak::FirstRule;
};

// One (action, direction, power) output. In emulation mode an action carries one value
// (Turn a direction, the others a power); in native mode Dash and Kick carry both.
struct ActionOutput {
  Action action = Action::DoNothing;
  double support = 0;  // 0 when none of its rules fired
  bool has_direction = false;
  double direction = 0;  // degrees, when has_direction
  bool has_power = false;
  double power = 0;  // percent, when has_power
  int rule = -1;     // the first rule with this support
};

// What the player does this cycle. `fired` is false when no rule has any support: then the
// player's default action applies.
struct Decision {
  bool fired = false;
  ActionOutput output;
};

class Engine {
 public:
  Engine(const RuleSet& rules, const Membership& membership, EngineOptions options = {});

  Decision decide(const Percept& percept) const;

  // Every action of the rule set with its support and values, in order of first appearance.
  // For tests, traces and the fuzzylite comparison; allocates the returned vector.
  std::vector<ActionOutput> evaluate(const Percept& percept) const;

  const EngineOptions& options() const { return options_; }

 private:
  // Literal table index: ((object * kTermCount) + term) * 2 + negated.
  static constexpr int kLiteralCount = kObjectCount * kTermCount * 2;
  static constexpr std::uint8_t kEndsGroup = 0x80;  // a premise followed by OR, or the last

  struct Contribution {  // one consequent set of one action, clipped at its strongest rule
    std::uint8_t set;    // Direction or Power index
  };
  struct Output {                      // one output variable (direction or power) of one action
    std::uint16_t first = 0, end = 0;  // range in contributions_
  };
  struct ActionSlot {
    Action action;
    Output direction, power;
  };
  struct CompiledRule {
    std::uint16_t first, end;             // range in premises_
    std::uint8_t slot;                    // index in slots_
    std::int16_t direction_contribution;  // index in contributions_, or -1
    std::int16_t power_contribution;
    std::uint8_t needs;  // bit 0: ball must be seen, bit 1: goal must be seen
  };
  struct Scratch;

  void fuzzify(const Percept& p, double* literal) const;
  void fire(const Percept& p, Scratch& s) const;
  ActionOutput output(const Percept& p, const Scratch& s, int slot) const;
  double defuzzify(const Percept& p, const Scratch& s, const Output& out, bool direction) const;
  double analytic_mom(const Percept& p, const Scratch& s, const Output& out, bool direction) const;
  double sampled_mom(const Percept& p, const Scratch& s, const Output& out, bool direction) const;
  Trapezoid direction_set(const Percept& p, std::uint8_t set) const;

  Membership membership_;
  EngineOptions options_;
  std::vector<std::uint8_t> premises_;
  std::vector<CompiledRule> rules_;
  std::vector<ActionSlot> slots_;
  std::vector<Contribution> contributions_;
  std::array<std::uint32_t, kObjectCount> used_terms_{};  // bit per Term, per object
};

}  // namespace brain
