#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "brain/config_reader.hpp"
#include "brain/membership.hpp"
#include "support/source_path.hpp"

namespace {

using namespace brain;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kSimple = read(test_support::source_path("rulesets/membership/simplesoccer.yaml"));

template <std::size_t N>
void expect_partition_of_unity(const Universe& u, const std::array<Trapezoid, N>& sets) {
  for (int i = 0; i <= 1000; ++i) {
    const double x = u.min + (u.max - u.min) * i / 1000.0;
    double sum = 0;
    int nonzero = 0;
    for (const Trapezoid& t : sets) {
      sum += t(x);
      nonzero += t(x) > 0;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "at " << x;
    EXPECT_LE(nonzero, 2) << "at " << x;
  }
}

TEST(Membership, ShippedDefaultsCoverEachUniverseAsAPartitionOfUnity) {
  for (Environment env : {Environment::SimpleSoccer, Environment::RoboCup}) {
    const Membership& m = default_membership(env);
    expect_partition_of_unity(m.distance, m.distance_sets);
    expect_partition_of_unity(m.direction, m.direction_sets);
    expect_partition_of_unity(m.power, m.power_sets);
  }
}

TEST(Membership, SetsAreOrderedAlongTheirUniverse) {
  const Membership& m = default_membership(Environment::SimpleSoccer);
  EXPECT_EQ(m.set(Term::At)(0), 1.0);
  EXPECT_EQ(m.set(Term::VeryFar)(70), 1.0);
  EXPECT_EQ(m.set(Term::Straight)(0), 1.0);
  EXPECT_EQ(m.set(Term::Left180)(-180), 1.0);
  EXPECT_EQ(m.set(Term::Right180)(180), 1.0);
  EXPECT_GT(m.set(Term::SlightlyLeft)(-10), 0.0);  // negative directions are to the left
  EXPECT_EQ(m.power_sets[0](0), 1.0);
  EXPECT_EQ(m.power_sets[6](100), 1.0);
}

TEST(Membership, CutIsWhereTheSetReachesAHeight) {
  const Trapezoid t{0, 10, 20, 40};
  const Interval c = t.cut(0.5);
  EXPECT_DOUBLE_EQ(c.lo, 5);
  EXPECT_DOUBLE_EQ(c.hi, 30);
  EXPECT_DOUBLE_EQ(t(c.lo), 0.5);
  EXPECT_DOUBLE_EQ(t(c.hi), 0.5);
}

void expect_error(const std::string& from, const std::string& to, const std::string& fragment) {
  std::string yaml = kSimple;
  const auto at = yaml.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  yaml.replace(at, from.size(), to);
  try {
    parse_membership(yaml, "m.yaml");
    FAIL() << "no error for " << to;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Membership, BadFilesGiveErrorsThatNameTheKey) {
  expect_error("Near:          [2, 4, 4, 6]", "Nearish:       [2, 4, 4, 6]",
               "'distance.sets.Nearish': unknown key");
  expect_error("Near:          [2, 4, 4, 6]", "Near:          [2, 4, 3, 6]",
               "'distance.sets.Near': expected a <= b <= c <= d");
  expect_error("Near:          [2, 4, 4, 6]", "Near:          [2, 4, 6]", "expected four numbers");
  expect_error("VeryHigh:      [80, 95, 100, 100]", "VeryHigh:      [80, 95, 100, 120]",
               "'power.sets.VeryHigh': the set leaves the range");
  expect_error("Near:          [2, 4, 4, 6]", "Near:          [2, 4, 4, x]",
               "'distance.sets.Near[3]': expected a number");
  expect_error("VeryFar:       [14, 18, 70, 70]", "VeryFar:       [14, 18, 60, 60]", "no set covers 60");
  expect_error("range: [-180, 180]", "range: [-90, 90]", "directions are degrees in [-180, 180]");
  expect_error("  half_width: 20", "  half_width: 0", "'toward.half_width': value 0 is outside");
  expect_error("    Near:          [2, 4, 4, 6]\n", "", "missing key 'distance.sets.Near'");
}

TEST(Membership, ErrorsGiveTheLine) {
  std::string yaml = kSimple;
  const std::string from = "Near:          [2, 4, 4, 6]";
  const auto at = yaml.find(from);
  const int line = 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n'));
  yaml.replace(at, from.size(), "Near:          [2, 4, 3, 6]");
  try {
    parse_membership(yaml, "m.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:" + std::to_string(line) + ":"), std::string::npos)
        << e.what();
  }
}

}  // namespace
