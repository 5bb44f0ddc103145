// A fuzzy rule-based player: each cycle it decides with its rule set and carries the chosen
// action out with the hand-coded mid-level skills of thesis Table 2. When it "is unable to
// determine an action" (thesis 3.4.1) it performs its default hunt action (Table 3): when no
// rule fires, and also when the chosen skill cannot act now (KickTowardGoal with the goal
// unseen, Dribble with the ball out of reach). An explicit DoNothing is an action.
//
// One primitive command per cycle. A skill of several commands (Dribble: kick, then dash)
// queues the rest, which run on the next cycles before the player decides again. GoToBall
// keeps dashing at the ball, re-aimed every cycle, until it is kickable or lost from view
// ("continues to dash ... until the ball is within the kickable distance"). When neither the
// skill nor the default action acts, no command is sent, so an action still in progress goes
// on ("otherwise no action is taken"). Hunt actions dash at full
// power; a "random direction" is uniform over the full circle, and the player keeps running
// that way for up to kHuntTicks cycles while the ball stays unseen: a fresh direction every
// cycle would only jitter it on the spot.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "brain/decision_memo.hpp"
#include "brain/engine.hpp"
#include "brain/word_table.hpp"
#include "skills/body.hpp"

namespace skills {

enum class DefaultAction : std::uint8_t { None, Hunt1, Hunt2, Hunt3 };  // Table 3, or nothing
inline constexpr brain::WordTable<DefaultAction, 4> kDefaultActionWords{{"none", "hunt1", "hunt2", "hunt3"}};
inline constexpr int kHuntTicks = 10;

// What the player did in its last cycle, for traces.
struct Act {
  enum class Source : std::uint8_t { Rule, Queued, GoToBall, Default, Idle } source = Source::Idle;
  brain::Decision decision;  // meaningful when source == Rule
};
inline constexpr brain::WordTable<Act::Source, 5> kSourceWords{
    {"rule", "queued", "goto_ball", "default", "idle"}};

class Player {
 public:
  // `engine` must outlive the player.
  Player(const brain::Engine& engine, DefaultAction default_action, std::uint64_t seed);

  void reset(std::uint64_t seed);  // a new game: forget queued commands, reseed hunts
  // Decides through `memo` (bound to this player's engine here), or directly with nullptr.
  void use_memo(brain::DecisionMemo* memo);
  void act(const Senses& senses, Body& body);
  const Act& last() const { return last_; }
  // Between cycles with nothing queued, no GoToBall run and no hunt run: the next act depends
  // on the senses and the random engine alone.
  bool settled() const { return next_ >= size_ && !going_to_ball_ && hunting_ == 0; }
  // Random numbers drawn since the last reset (hunt directions and turns).
  std::uint64_t draws() const { return draws_; }

 private:
  struct Primitive {
    enum class Kind : std::uint8_t { Turn, Dash, Kick } kind;
    double direction;
    double power;
  };
  void perform(const brain::ActionOutput& out, const Senses& s, Body& body);
  void hunt(DefaultAction which, const Senses& s, Body& body);
  void run_random(const Body& body);
  // Queue "go/kick toward direction d": directly, or turn first when the body cannot aim.
  void aim(Primitive::Kind kind, double direction, double power, const Body& body);
  void push(Primitive p) { queue_[size_++] = p; }
  void issue(const Primitive& p, Body& body) const;
  double random_direction();

  const brain::Engine* engine_;
  brain::DecisionMemo* memo_ = nullptr;
  DefaultAction default_;
  std::mt19937_64& rng();  // seeded at the first draw: most games of a rule set never draw
  std::uint64_t seed_;
  std::optional<std::mt19937_64> rng_;
  std::array<Primitive, 4> queue_{};
  int size_ = 0, next_ = 0;
  bool going_to_ball_ = false;
  int hunting_ = 0;  // cycles left of a random hunt run
  Primitive hunt_run_{};
  double go_power_ = 0;
  std::uint64_t draws_ = 0;
  Act last_;
};

}  // namespace skills
