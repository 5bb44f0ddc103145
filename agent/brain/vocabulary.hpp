// The words of the rule language (thesis 4.5, 6.3, 6.5.4): objects, linguistic sets, actions.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace brain {

// Opponent is ours, beyond the thesis: the nearest opponent the player sees, for a player that
// must get past a goalkeeper and defenders (SkillSet::opponent_premise).
enum class Object : std::uint8_t { Ball, Goal, Opponent };
inline constexpr int kObjectCount = 3;

// Premise sets: eight distance sets, nine direction sets, and VISIBLE (thesis 6.5.4).
// (rows as the thesis groups the sets)
// clang-format off
enum class Term : std::uint8_t {
  At, VeryNear, Near, SlightlyNear, MediumDistant, SlightlyFar, Far, VeryFar,
  Left180, VeryLeft, Left, SlightlyLeft, Straight, SlightlyRight, Right, VeryRight, Right180,
  Visible
};
// clang-format on
inline constexpr int kDistanceCount = 8;
inline constexpr int kDirectionCount = 9;
inline constexpr int kTermCount = kDistanceCount + kDirectionCount + 1;

constexpr bool is_distance(Term t) { return static_cast<int>(t) < kDistanceCount; }
constexpr bool is_direction(Term t) { return !is_distance(t) && t != Term::Visible; }

// Consequent directions: the nine direction sets plus TOWARDBALL and TOWARDGOAL (thesis 6.3).
// clang-format off
enum class Direction : std::uint8_t {
  Left180, VeryLeft, Left, SlightlyLeft, Straight, SlightlyRight, Right, VeryRight, Right180,
  TowardBall, TowardGoal
};
// clang-format on
inline constexpr int kConsequentDirectionCount = kDirectionCount + 2;

enum class Power : std::uint8_t { VeryLow, Low, SlightlyLow, MediumPower, SlightlyHigh, High, VeryHigh };
inline constexpr int kPowerCount = 7;

// Shoot is ours, beyond the thesis: KickTowardGoal aimed where the opponents seen are furthest
// from the ball's way (skills/shot.hpp), the skill a player needs once there is a goalkeeper.
// clang-format off
enum class Action : std::uint8_t {
  Turn, Dash, Kick, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal,
  Dribble, DoNothing, Hunt, Shoot
};
// clang-format on
inline constexpr int kActionCount = 12;

enum class Connector : std::uint8_t { And, Or };

// Which arguments a consequent of an action carries. Turn takes a direction; Dash and Kick take
// a power and, in native mode, a direction; DoNothing and Hunt take nothing; the rest a power.
struct Signature {
  bool direction = false;
  bool power = false;
};
enum class Mode : std::uint8_t { Emulation, Native };
Signature signature(Action action, Mode mode);

// Canonical words (CamelCase, as the thesis prints rules).
std::string_view word(Object o);
std::string_view word(Term t);
std::string_view word(Direction d);
std::string_view word(Power p);
std::string_view word(Action a);
std::string_view word(Connector c);

// Word look-up, case-insensitive; the power aliases of thesis 4.7.6.1 (VerySoft, Soft, ...,
// VeryHard) map to the canonical powers.
std::optional<Object> parse_object(std::string_view s);
std::optional<Term> parse_term(std::string_view s);
std::optional<Direction> parse_direction(std::string_view s);
std::optional<Power> parse_power(std::string_view s);
std::optional<Action> parse_action(std::string_view s);

// The direction set a consequent direction names, if it is one of the nine (not Toward*).
constexpr std::optional<int> direction_set(Direction d) {
  const int i = static_cast<int>(d);
  return i < kDirectionCount ? std::optional<int>(i) : std::nullopt;
}

}  // namespace brain
