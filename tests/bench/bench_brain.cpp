// Speed of one fuzzy decision (fuzzify, fire, aggregate, defuzzify, select), the cost every
// SimpleSoccer tick pays. Rule sets are decoded from random 64-gene chromosomes (thesis 7.3).
//
// After the Google Benchmark cases, when the `fuzzylite` command is installed, the same rule
// sets and percepts are timed in fuzzylite 6 out of process (`fuzzylite benchmark`, which
// evaluates the exported engine on an FLD file) and side by side with our engine.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "brain/fll.hpp"
#include "brain/rule_text.hpp"
#include "ga/chromosome.hpp"
#include "support/source_path.hpp"

namespace {

using namespace brain;

constexpr int kRuleSets = 100;
constexpr int kPercepts = 256;

std::vector<Percept> percepts() {
  ga::Rng rng(99);
  std::vector<Percept> out;
  for (int i = 0; i < kPercepts; ++i) {
    Percept p;
    p.ball_visible = ga::chance(rng, 0.8);
    p.ball_distance = 20 * ga::uniform01(rng);
    p.ball_direction = 135 * ga::uniform01(rng) - 67.5;
    p.goal_visible = ga::chance(rng, 0.5);
    p.goal_distance = 15 * ga::uniform01(rng);
    p.goal_direction = 135 * ga::uniform01(rng) - 67.5;
    out.push_back(p);
  }
  return out;
}

std::vector<RuleSet> rule_sets(Mode mode) {
  const ga::Alphabet alphabet(mode == Mode::Native ? SkillSet::full(Mode::Native) : SkillSet::chapter4());
  ga::Rng rng(7);
  std::vector<RuleSet> out;
  while (out.size() < kRuleSets) {
    ga::Chromosome c;
    do c = ga::random_chromosome(rng, alphabet, 64);
    while (c.size() != 64);
    RuleSet rs = ga::decode(c);
    if (!rs.rules.empty()) out.push_back(std::move(rs));
  }
  return out;
}

std::vector<Engine> engines(Mode mode, Defuzzifier defuzzifier) {
  EngineOptions options;
  options.mode = mode;
  options.defuzzifier = defuzzifier;
  std::vector<Engine> out;
  for (const RuleSet& rs : rule_sets(mode))
    out.emplace_back(rs, default_membership(Environment::SimpleSoccer), options);
  return out;
}

void run(benchmark::State& state, const std::vector<Engine>& es) {
  const std::vector<Percept> ps = percepts();
  std::size_t e = 0, p = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(es[e].decide(ps[p]));
    if (++p == ps.size()) {
      p = 0;
      e = (e + 1) % es.size();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Decide64GeneEmulation(benchmark::State& state) {
  static const auto es = engines(Mode::Emulation, Defuzzifier::MeanOfMaximum);
  run(state, es);
}
void BM_Decide64GeneNative(benchmark::State& state) {
  static const auto es = engines(Mode::Native, Defuzzifier::MeanOfMaximum);
  run(state, es);
}
void BM_Decide64GeneFuzzyliteCompatible(benchmark::State& state) {
  static const auto es = engines(Mode::Emulation, Defuzzifier::FuzzyliteMeanOfMaximum);
  run(state, es);
}
void BM_DecideThesisSimpleSoccerRuleSet(benchmark::State& state) {
  static const std::vector<Engine> es{
      Engine(load_rules(test_support::source_path("rulesets/thesis-simplesoccer.rules")),
             default_membership(Environment::SimpleSoccer))};
  run(state, es);
}
BENCHMARK(BM_Decide64GeneEmulation);
BENCHMARK(BM_Decide64GeneNative);
BENCHMARK(BM_Decide64GeneFuzzyliteCompatible);
BENCHMARK(BM_DecideThesisSimpleSoccerRuleSet);

// ---- side by side with fuzzylite -------------------------------------------------------

std::string fuzzylite_command() {
  if (const char* env = std::getenv("FUZZYLITE")) return env;
  for (const char* dir : {"/usr/bin", "/usr/local/bin"}) {
    const std::string path = std::string(dir) + "/fuzzylite";
    if (::access(path.c_str(), X_OK) == 0) return path;
  }
  return {};
}

std::string run_command(const std::string& cmd) {
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    ::pclose(pipe);
  }
  return out;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, '\t');) out.push_back(cell);
  return out;
}

// fuzzylite's `benchmark` prints a tab-separated table whose mean(t) column is the mean time,
// in nanoseconds, of one pass over all FLD rows.
double fuzzylite_ns_per_row(const std::string& command, const std::filesystem::path& dir,
                            const std::string& fll, const std::vector<Percept>& ps, int runs) {
  std::ofstream(dir / "e.fll") << fll;
  {
    std::ofstream in(dir / "in.fld");
    for (const Percept& p : ps) in << fld_inputs(p) << "\n";
  }
  // `benchmark` needs the expected outputs too: let fuzzylite write them first.
  run_command(command + " -i " + (dir / "e.fll").string() + " -of fld -d " + (dir / "in.fld").string() +
              " -o " + (dir / "expected.fld").string() + " -dheader true -dinputs true 2>&1");
  std::stringstream out(run_command(command + " benchmark " + (dir / "e.fll").string() + " " +
                                    (dir / "expected.fld").string() + " " + std::to_string(runs) + " 2>&1"));
  std::vector<std::string> header;
  for (std::string line; std::getline(out, line);) {
    const auto cells = split_tabs(line);
    if (header.empty()) {
      if (line.find("mean(t)") != std::string::npos) header = cells;
      continue;
    }
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i)
      if (header[i] == "mean(t)") return std::atof(cells[i].c_str()) / static_cast<double>(ps.size());
  }
  return -1;
}

template <typename F>
double ours_ns_per_row(F&& f, const std::vector<Percept>& ps, int runs) {
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < runs; ++r)
    for (const Percept& p : ps) benchmark::DoNotOptimize(f(p));
  const std::chrono::duration<double, std::nano> ns = std::chrono::steady_clock::now() - start;
  return ns.count() / runs / static_cast<double>(ps.size());
}

void compare_with_fuzzylite() {
  const std::string command = fuzzylite_command();
  if (command.empty()) {
    std::printf("\nfuzzylite not installed: side-by-side comparison skipped\n");
    return;
  }
  const auto dir = std::filesystem::temp_directory_path() / ("bench-brain-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<Percept> ps = percepts();
  std::vector<std::pair<std::string, RuleSet>> cases;
  for (const char* name : {"thesis-simplesoccer", "thesis-robocup"})
    cases.emplace_back(name, load_rules(test_support::source_path("rulesets/") + name + ".rules"));
  const auto random = rule_sets(Mode::Emulation);
  for (int i = 0; i < 5; ++i)
    cases.emplace_back("random-64-gene-" + std::to_string(i), random[static_cast<std::size_t>(i)]);

  std::printf(
      "\nSide by side, ns per evaluation of one percept (%d percepts, fuzzylite: mean of 20 passes):\n",
      kPercepts);
  std::printf("%-22s %5s %12s %12s %14s %14s %9s %9s\n", "rule set", "rules", "fuzzylite", "fl plain",
              "ours decide", "ours all acts", "speed-up", "vs plain");
  double sum_ratio = 0, sum_plain = 0;
  for (const auto& [name, rs] : cases) {
    EngineOptions options;
    options.defuzzifier = Defuzzifier::FuzzyliteMeanOfMaximum;  // the same sampled work as fuzzylite
    const Engine compatible(rs, default_membership(Environment::SimpleSoccer), options);
    const Engine analytic(rs, default_membership(Environment::SimpleSoccer));
    const Membership& m = default_membership(Environment::SimpleSoccer);
    const double theirs = fuzzylite_ns_per_row(command, dir, to_fll(rs, m, options), ps, 20);
    const double plain =
        fuzzylite_ns_per_row(command, dir, to_fll(rs, m, options, name, FllForm::Plain), ps, 20);
    const double decide = ours_ns_per_row([&](const Percept& p) { return analytic.decide(p); }, ps, 2000);
    const double all =
        ours_ns_per_row([&](const Percept& p) { return compatible.evaluate(p).size(); }, ps, 200);
    std::printf("%-22s %5zu %12.0f %12.0f %14.1f %14.1f %8.0fx %8.0fx\n", name.c_str(), rs.rules.size(),
                theirs, plain, decide, all, theirs / decide, plain / decide);
    sum_ratio += theirs / decide;
    sum_plain += plain / decide;
  }
  std::printf("mean speed-up of decide() over fuzzylite: %.0fx (the exact export), %.0fx (plain Mamdani)\n",
              sum_ratio / static_cast<double>(cases.size()), sum_plain / static_cast<double>(cases.size()));
  std::printf(
      "(\"fuzzylite\": the exact export, whose support blocks repeat every rule once more; \"fl plain\": the "
      "same\n"
      "rules as a plain Mamdani engine, one rule block and fuzzylite's own mean of maximum; \"ours all "
      "acts\"\n"
      "computes every action's sampled mean of maximum, as fuzzylite does)\n");
  std::filesystem::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  compare_with_fuzzylite();
  return 0;
}
