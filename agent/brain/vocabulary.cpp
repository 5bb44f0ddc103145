#include "brain/vocabulary.hpp"

#include <cctype>

namespace brain {
namespace {

constexpr std::array<std::string_view, kObjectCount> kObjects{"Ball", "Goal", "Opponent"};
constexpr std::array<std::string_view, kTermCount> kTerms{
    "At",       "VeryNear",      "Near",    "SlightlyNear", "MediumDistant", "SlightlyFar",
    "Far",      "VeryFar",       "Left180", "VeryLeft",     "Left",          "SlightlyLeft",
    "Straight", "SlightlyRight", "Right",   "VeryRight",    "Right180",      "Visible"};
constexpr std::array<std::string_view, kConsequentDirectionCount> kDirections{
    "Left180", "VeryLeft",  "Left",     "SlightlyLeft", "Straight",  "SlightlyRight",
    "Right",   "VeryRight", "Right180", "TowardBall",   "TowardGoal"};
constexpr std::array<std::string_view, kPowerCount> kPowers{
    "VeryLow", "Low", "SlightlyLow", "MediumPower", "SlightlyHigh", "High", "VeryHigh"};
// The RoboCup rule set of thesis 4.7.6.1 speaks of kick and dash strength instead.
constexpr std::array<std::string_view, kPowerCount> kPowerAliases{
    "VerySoft", "Soft", "SlightlySoft", "Medium", "SlightlyHard", "Hard", "VeryHard"};
constexpr std::array<std::string_view, kActionCount> kActions{
    "Turn",          "Dash",      "Kick",           "RunTowardGoal",
    "RunTowardBall", "GoToBall",  "KickTowardGoal", "DribbleTowardGoal",
    "Dribble",       "DoNothing", "Hunt",           "Shoot"};

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

template <typename E, std::size_t N>
std::optional<E> find(const std::array<std::string_view, N>& words, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (iequal(words[i], s)) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace

Signature signature(Action action, Mode mode) {
  switch (action) {
    case Action::Turn: return {true, false};
    case Action::Dash:
    case Action::Kick: return {mode == Mode::Native, true};
    case Action::DoNothing:
    case Action::Hunt: return {false, false};
    default: return {false, true};
  }
}

std::string_view word(Object o) { return kObjects[static_cast<std::size_t>(o)]; }
std::string_view word(Term t) { return kTerms[static_cast<std::size_t>(t)]; }
std::string_view word(Direction d) { return kDirections[static_cast<std::size_t>(d)]; }
std::string_view word(Power p) { return kPowers[static_cast<std::size_t>(p)]; }
std::string_view word(Action a) { return kActions[static_cast<std::size_t>(a)]; }
std::string_view word(Connector c) { return c == Connector::And ? "and" : "or"; }

std::optional<Object> parse_object(std::string_view s) { return find<Object>(kObjects, s); }
std::optional<Term> parse_term(std::string_view s) { return find<Term>(kTerms, s); }
std::optional<Direction> parse_direction(std::string_view s) { return find<Direction>(kDirections, s); }
std::optional<Power> parse_power(std::string_view s) {
  if (auto p = find<Power>(kPowers, s)) return p;
  return find<Power>(kPowerAliases, s);
}
std::optional<Action> parse_action(std::string_view s) { return find<Action>(kActions, s); }

}  // namespace brain
