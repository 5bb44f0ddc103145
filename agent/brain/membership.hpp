// Membership functions of the linguistic sets (thesis 4.3.2): the "database" of the fuzzy
// inference system. Every set is a trapezoid; a triangle has b == c, a shoulder a == b or c == d.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "brain/vocabulary.hpp"
#include "brain/word_table.hpp"

namespace brain {

struct Interval {
  double lo = 0;
  double hi = 0;
};

struct Trapezoid {
  double a = 0, b = 0, c = 0, d = 0;
  friend bool operator==(const Trapezoid&, const Trapezoid&) = default;

  double operator()(double x) const {
    if (x < a || x > d) return 0.0;
    if (x < b) return (x - a) / (b - a);
    if (x <= c) return 1.0;
    if (x < d) return (d - x) / (d - c);
    return 0.0;  // x == d < c is impossible; x == d > c: the foot
  }
  // The points where the set reaches at least h, 0 < h <= 1.
  Interval cut(double h) const { return {a + h * (b - a), d - h * (d - c)}; }
};

struct Universe {
  double min = 0;
  double max = 0;
  double clamp(double x) const { return x < min ? min : (x > max ? max : x); }
  friend bool operator==(const Universe&, const Universe&) = default;
};

struct Membership {
  Universe distance;
  std::array<Trapezoid, kDistanceCount> distance_sets{};  // indexed by Term (At..VeryFar)
  Universe direction;
  std::array<Trapezoid, kDirectionCount> direction_sets{};  // Left180..Right180
  Universe power;
  std::array<Trapezoid, kPowerCount> power_sets{};
  // TowardBall / TowardGoal: a triangle of this half-width centred on the target's direction.
  double toward_half_width = 20;

  friend bool operator==(const Membership&, const Membership&) = default;

  const Trapezoid& set(Term t) const {
    const auto i = static_cast<std::size_t>(t);
    return is_distance(t) ? distance_sets[i] : direction_sets[i - kDistanceCount];
  }
};

class ConfigNode;
}  // namespace brain
namespace YAML {
class Emitter;
}  // namespace YAML
namespace brain {

// Reads membership functions from YAML; errors name `source`, the key and its line.
Membership parse_membership(std::string_view yaml, const std::string& source);
Membership load_membership(const std::string& path);
// The same from a mapping of a larger file (a rule file's player profile).
Membership read_membership(const ConfigNode& node);
// The functions as YAML that read_membership takes back unchanged, each line led by `indent`.
std::string membership_yaml(const Membership& m, const std::string& indent);
// The same as a mapping into a larger document (an experiment, a profile).
void emit_membership(YAML::Emitter& out, const Membership& m);

// The shipped defaults (rulesets/membership/*.yaml, compiled in).
enum class Environment { SimpleSoccer, RoboCup };
inline constexpr WordTable<Environment, 2> kEnvironmentWords{{"simplesoccer", "robocup"}};
const Membership& default_membership(Environment env);

}  // namespace brain
