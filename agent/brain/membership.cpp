#include "brain/membership.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "brain/config_reader.hpp"

namespace embedded {
extern const std::string_view membership_simplesoccer;
extern const std::string_view membership_robocup;
}  // namespace embedded

namespace brain {
namespace {

Universe read_range(const ConfigNode& node) {
  const ConfigNode range = node["range"];
  if (range.size() != 2) range.fail("expected [min, max]");
  Universe u{range.at(0).number(), range.at(1).number()};
  if (!(u.min < u.max)) range.fail("expected min < max");
  return u;
}

Trapezoid read_trapezoid(const ConfigNode& node, const Universe& u) {
  if (node.size() != 4) node.fail("expected four numbers [a, b, c, d]");
  Trapezoid t{node.at(0).number(), node.at(1).number(), node.at(2).number(), node.at(3).number()};
  if (!(t.a <= t.b && t.b <= t.c && t.c <= t.d)) node.fail("expected a <= b <= c <= d");
  if (t.a < u.min || t.d > u.max) node.fail("the set leaves the range");
  return t;
}

// Every point of the universe must belong to some set, or a crisp input could fuzzify to
// nothing at all. Checked on a fine grid that includes every vertex.
template <std::size_t N>
void check_covered(const ConfigNode& node, const Universe& u, const std::array<Trapezoid, N>& sets) {
  std::vector<double> xs;
  for (int i = 0; i <= 10000; ++i) xs.push_back(u.min + (u.max - u.min) * i / 10000.0);
  for (const Trapezoid& t : sets) xs.insert(xs.end(), {t.a, t.b, t.c, t.d});
  for (double x : xs) {
    double best = 0;
    for (const Trapezoid& t : sets) best = std::max(best, t(x));
    if (best <= 0) {
      std::ostringstream out;
      out << "no set covers " << x << " of the range [" << u.min << ", " << u.max << "]";
      node.fail(out.str());
    }
  }
}

template <typename E, std::size_t N>
std::array<Trapezoid, N> read_sets(const ConfigNode& variable, const Universe& u, std::string_view (*name)(E),
                                   int offset) {
  const ConfigNode sets = variable["sets"];
  std::vector<std::string> names;
  for (std::size_t i = 0; i < N; ++i) names.emplace_back(name(static_cast<E>(static_cast<int>(i) + offset)));
  sets.only_keys(names);
  std::array<Trapezoid, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = read_trapezoid(sets[names[i]], u);
  check_covered(sets, u, out);
  return out;
}

std::string_view term_word(Term t) { return word(t); }
std::string_view power_word(Power p) { return word(p); }

}  // namespace

Membership parse_membership(std::string_view yaml, const std::string& source) {
  return read_membership(ConfigNode::parse(yaml, source));
}

Membership read_membership(const ConfigNode& root) {
  if (!root.is_map()) root.fail("expected a mapping of distance, direction, power and toward");
  root.only_keys({"distance", "direction", "power", "toward"});
  Membership m;
  const ConfigNode distance = root["distance"];
  distance.only_keys({"range", "sets"});
  m.distance = read_range(distance);
  if (m.distance.min != 0) distance["range"].fail("distances start at 0");
  m.distance_sets = read_sets<Term, kDistanceCount>(distance, m.distance, term_word, 0);

  const ConfigNode direction = root["direction"];
  direction.only_keys({"range", "sets"});
  m.direction = read_range(direction);
  if (m.direction.min != -180 || m.direction.max != 180)
    direction["range"].fail("directions are degrees in [-180, 180]");
  m.direction_sets = read_sets<Term, kDirectionCount>(direction, m.direction, term_word, kDistanceCount);

  const ConfigNode power = root["power"];
  power.only_keys({"range", "sets"});
  m.power = read_range(power);
  m.power_sets = read_sets<Power, kPowerCount>(power, m.power, power_word, 0);

  const ConfigNode toward = root["toward"];
  toward.only_keys({"half_width"});
  m.toward_half_width = toward["half_width"].number_in(1e-6, 180);
  return m;
}

namespace {

template <std::size_t N, typename Name>
void emit_variable(YAML::Emitter& out, const char* name, const Universe& u,
                   const std::array<Trapezoid, N>& sets, Name set_name) {
  out << YAML::Key << name << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << shortest_number(u.min)
      << shortest_number(u.max) << YAML::EndSeq;
  out << YAML::Key << "sets" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < N; ++i) {
    const Trapezoid& t = sets[i];
    out << YAML::Key << std::string(set_name(i)) << YAML::Value << YAML::Flow << YAML::BeginSeq
        << shortest_number(t.a) << shortest_number(t.b) << shortest_number(t.c) << shortest_number(t.d)
        << YAML::EndSeq;
  }
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace

void emit_membership(YAML::Emitter& out, const Membership& m) {
  const auto term = [](std::size_t i) { return word(static_cast<Term>(i)); };
  const auto direction = [](std::size_t i) { return word(static_cast<Term>(i + kDistanceCount)); };
  const auto power = [](std::size_t i) { return word(static_cast<Power>(i)); };
  out << YAML::BeginMap;
  emit_variable(out, "distance", m.distance, m.distance_sets, term);
  emit_variable(out, "direction", m.direction, m.direction_sets, direction);
  emit_variable(out, "power", m.power, m.power_sets, power);
  out << YAML::Key << "toward" << YAML::Value << YAML::BeginMap << YAML::Key << "half_width" << YAML::Value
      << shortest_number(m.toward_half_width) << YAML::EndMap;
  out << YAML::EndMap;
}

std::string membership_yaml(const Membership& m, const std::string& indent) {
  YAML::Emitter out;
  emit_membership(out, m);
  return emitted_text(out, indent);
}

Membership load_membership(const std::string& path) {
  return parse_membership(read_config_text(path, "membership file"), path);
}

const Membership& default_membership(Environment env) {
  static const Membership simple =
      parse_membership(embedded::membership_simplesoccer, "rulesets/membership/simplesoccer.yaml");
  static const Membership robocup =
      parse_membership(embedded::membership_robocup, "rulesets/membership/robocup.yaml");
  return env == Environment::SimpleSoccer ? simple : robocup;
}

}  // namespace brain
