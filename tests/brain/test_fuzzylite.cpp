// Differential test: our engine against fuzzylite 6 (run out of process: it is GPL-3) on random
// rule sets and percepts. In the fuzzylite-compatible defuzzification mode both engines must
// agree on every action's support (to 1e-9), on the chosen action, and on every value (to 1e-9).
// Skips when the fuzzylite command is not installed (Debian package `fuzzylite`).
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "brain/fll.hpp"
#include "ga/chromosome.hpp"

namespace {

using namespace brain;
namespace fsys = std::filesystem;

std::string fuzzylite_command() {
  if (const char* env = std::getenv("FUZZYLITE")) return env;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');)
      if (!dir.empty() && ::access((dir + "/fuzzylite").c_str(), X_OK) == 0) return dir + "/fuzzylite";
  }
  return {};
}

Percept random_percept(ga::Rng& rng) {
  Percept p;
  p.ball_visible = ga::chance(rng, 0.8);
  p.ball_distance = 25 * ga::uniform01(rng);
  p.ball_direction = 360 * ga::uniform01(rng) - 180;
  p.goal_visible = ga::chance(rng, 0.6);
  p.goal_distance = 70 * ga::uniform01(rng);
  p.goal_direction = 360 * ga::uniform01(rng) - 180;
  p.opponent_visible = ga::chance(rng, 0.7);
  p.opponent_distance = 30 * ga::uniform01(rng);
  p.opponent_direction = 360 * ga::uniform01(rng) - 180;
  return p;
}

// Runs fuzzylite on the exported engine; one row of output values per percept.
std::vector<std::vector<double>> run_fuzzylite(const std::string& command, const std::string& fll,
                                               const std::vector<Percept>& percepts, const fsys::path& dir) {
  std::ofstream(dir / "engine.fll") << fll;
  {
    std::ofstream in(dir / "inputs.fld");
    for (const Percept& p : percepts) in << fld_inputs(p) << "\n";
  }
  const std::string cmd = command + " -i " + (dir / "engine.fll").string() + " -of fld -d " +
                          (dir / "inputs.fld").string() + " -o " + (dir / "out.fld").string() +
                          " -decimals 12 -dheader false -dinputs false > " + (dir / "log.txt").string() +
                          " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream log(dir / "log.txt");
    std::stringstream s;
    s << log.rdbuf();
    ADD_FAILURE() << "fuzzylite failed: " << s.str() << "\n" << fll;
    return {};
  }
  std::vector<std::vector<double>> rows;
  std::ifstream out(dir / "out.fld");
  for (std::string line; std::getline(out, line);) {
    if (line.empty()) continue;
    std::stringstream s(line);
    std::vector<double> row;
    for (std::string v; s >> v;) row.push_back(v == "nan" ? NAN : std::stod(v));
    rows.push_back(row);
  }
  return rows;
}

struct Counts {
  int fired_supports = 0;  // supports above 0 that were compared
  int values = 0;          // defuzzified values that were compared
};

void compare(Counts& counts, const Engine& ours, const std::vector<Percept>& percepts,
             const std::vector<std::vector<double>>& theirs, const std::vector<std::string>& names,
             const std::string& context) {
  ASSERT_EQ(theirs.size(), percepts.size()) << context;
  auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return static_cast<int>(c);
    return -1;
  };
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    ASSERT_EQ(theirs[i].size(), names.size()) << context;
    const Decision chosen = ours.decide(percepts[i]);
    double their_best = 0, their_chosen = 0;
    for (const ActionOutput& a : ours.evaluate(percepts[i])) {
      const std::string action(word(a.action));
      const double support = theirs[i][static_cast<std::size_t>(column(action + "_support"))];
      EXPECT_NEAR(a.support, support, 1e-9) << context << " row " << i << " " << action;
      their_best = std::max(their_best, support);
      if (chosen.fired && a.action == chosen.output.action) their_chosen = support;
      if (a.support <= 1e-6) continue;  // fuzzylite ignores degrees within its epsilon of 0
      ++counts.fired_supports;
      counts.values += a.has_direction + a.has_power;
      if (a.has_direction) {
        EXPECT_NEAR(a.direction, theirs[i][static_cast<std::size_t>(column(action + "_direction"))], 1e-9)
            << context << " row " << i << " " << action << " direction";
      }
      if (a.has_power) {
        EXPECT_NEAR(a.power, theirs[i][static_cast<std::size_t>(column(action + "_power"))], 1e-9)
            << context << " row " << i << " " << action << " power";
      }
    }
    if (chosen.fired) {
      EXPECT_NEAR(their_chosen, their_best, 1e-9) << context << " row " << i;
    } else {
      EXPECT_EQ(their_best, 0.0) << context << " row " << i;
    }
  }
}

TEST(Fuzzylite, AgreesOnRandomRuleSetsInCompatibleMode) {
  const std::string command = fuzzylite_command();
  if (command.empty()) GTEST_SKIP() << "fuzzylite is not installed";
  const fsys::path dir = fsys::temp_directory_path() / ("brain-fuzzylite-" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  ga::Rng rng(2024);
  Counts counts;
  for (Mode mode : {Mode::Emulation, Mode::Native}) {
    for (Unseen unseen : {Unseen::Zero, Unseen::Complement}) {
      const ga::Alphabet alphabet(SkillSet::full(mode));
      for (int k = 0; k < 40; ++k) {
        const RuleSet rules = ga::decode(ga::random_chromosome(rng, alphabet, 64));
        if (rules.rules.empty()) continue;
        EngineOptions options;
        options.mode = mode;
        options.unseen = unseen;
        options.defuzzifier = Defuzzifier::FuzzyliteMeanOfMaximum;
        const Membership& m = default_membership(k % 2 ? Environment::RoboCup : Environment::SimpleSoccer);
        const Engine ours(rules, m, options);
        std::vector<Percept> percepts;
        for (int i = 0; i < 25; ++i) percepts.push_back(random_percept(rng));
        const std::string fll = to_fll(rules, m, options);
        const auto theirs = run_fuzzylite(command, fll, percepts, dir);
        const auto names = fll_outputs(rules, mode);
        compare(counts, ours, percepts, theirs, names, "set " + std::to_string(k) + ":\n" + fll);
        if (HasFailure()) {
          fsys::remove_all(dir);
          return;
        }
      }
    }
  }
  fsys::remove_all(dir);
  // The comparison must have exercised the engines, not only agreed on silence.
  EXPECT_GT(counts.fired_supports, 2000);
  EXPECT_GT(counts.values, 2000);
  std::printf("compared %d fired supports and %d values\n", counts.fired_supports, counts.values);
}

// The plain Mamdani export (for speed comparisons) computes the same values as the exact one:
// it leaves out the support blocks, nothing else.
TEST(Fuzzylite, ThePlainExportComputesTheSameValues) {
  const std::string command = fuzzylite_command();
  if (command.empty()) GTEST_SKIP() << "fuzzylite is not installed";
  const fsys::path dir =
      fsys::temp_directory_path() / ("brain-fuzzylite-plain-" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  ga::Rng rng(77);
  int compared = 0;
  for (Mode mode : {Mode::Emulation, Mode::Native}) {
    const ga::Alphabet alphabet(SkillSet::full(mode));
    for (int k = 0; k < 10; ++k) {
      const RuleSet rules = ga::decode(ga::random_chromosome(rng, alphabet, 64));
      if (rules.rules.empty()) continue;
      EngineOptions options;
      options.mode = mode;
      options.defuzzifier = Defuzzifier::FuzzyliteMeanOfMaximum;
      const Membership& m = default_membership(Environment::SimpleSoccer);
      std::vector<Percept> percepts;
      for (int i = 0; i < 25; ++i) percepts.push_back(random_percept(rng));
      const std::string plain = to_fll(rules, m, options, "plain", FllForm::Plain);
      EXPECT_EQ(plain.find("_support"), std::string::npos);
      const auto exact = run_fuzzylite(command, to_fll(rules, m, options), percepts, dir);
      const auto values = run_fuzzylite(command, plain, percepts, dir);
      const auto exact_names = fll_outputs(rules, mode);
      const auto plain_names = fll_outputs(rules, mode, FllForm::Plain);
      ASSERT_EQ(values.size(), exact.size());
      for (std::size_t row = 0; row < values.size(); ++row) {
        ASSERT_EQ(values[row].size(), plain_names.size()) << plain;
        for (std::size_t c = 0; c < plain_names.size(); ++c) {
          const auto at =
              std::find(exact_names.begin(), exact_names.end(), plain_names[c]) - exact_names.begin();
          const double a = exact[row][static_cast<std::size_t>(at)], b = values[row][c];
          EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b)
              << plain_names[c] << ": " << a << " vs " << b;
          ++compared;
        }
      }
    }
  }
  fsys::remove_all(dir);
  EXPECT_GT(compared, 1000);
}

}  // namespace
