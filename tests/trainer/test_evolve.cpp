// End to end: `trainer evolve` run folders, resume, thread-count independence, bad input.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "brain/config_reader.hpp"
#include "brain/rule_text.hpp"
#include "experiment/experiment.hpp"
#include "rcss/server.hpp"
#include "run/evolve.hpp"
#include "run/series.hpp"
#include "run_folder/run_folder.hpp"
#include "run_folder/seeding.hpp"
#include "support/error_of.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"
#include "support/yaml_strings.hpp"

namespace {

namespace fsys = std::filesystem;

std::string read(const fsys::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Evolve : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = (dir_ / "small.yaml").string();
    std::ofstream(config_) << "name: small\ntrials: 2\nseed: 5\nsnapshots: [2]\n"
                              "ga:\n  population: 30\n  generations: 4\n  target_fitness: 0\n"
                              "player:\n  mode: emulation\n  actions: [Turn, Dash, Kick, GoToBall, "
                              "DribbleTowardGoal, Dribble]\n";
  }
  fsys::path evolve(const std::string& name, int threads, int stop_after = 0) {
    run::EvolveOptions o;
    o.config = config_;
    o.out = (dir_ / name).string();
    o.threads = threads;
    o.stop_after = stop_after;
    EXPECT_EQ(run::evolve(o), 0);
    return dir_ / name;
  }

  test_support::ScratchDir scratch_{"trainer-test"};
  fsys::path dir_ = scratch_.path();
  std::string config_;
};

TEST_F(Evolve, WritesARunFolder) {
  const fsys::path run = evolve("a", 2);
  for (const char* f :
       {"config.yaml", "membership.yaml", "simplesoccer.yaml", "best.rules", "trials.csv", "average.svg",
        "best.svg", "goals.svg", "trial-01/generations.csv", "trial-01/checkpoint.txt", "trial-01/best.rules",
        "trial-02/best.rules", "trial-01/ring-0002.svg"})
    EXPECT_TRUE(fsys::exists(run / f)) << f;
  const std::string csv = read(run / "trial-02/generations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header and four generations
  EXPECT_NO_THROW(brain::load_rules((run / "best.rules").string()));
  // The resolved configuration reproduces the experiment.
  const experiment::Experiment e = experiment::load_experiment((run / "config.yaml").string());
  EXPECT_EQ(e.ga.population, 30);
  EXPECT_EQ(e.trials, 2);
  EXPECT_FALSE(e.skills.allows(brain::Action::RunTowardGoal));
  EXPECT_NE(read(run / "average.svg").find("<polyline"), std::string::npos);
  // The ring graph shows every rule set of the population (30) at generation 2.
  const std::string ring = read(run / "trial-01/ring-0002.svg");
  std::size_t dots = 0;
  for (std::size_t at = ring.find("<circle"); at != std::string::npos; at = ring.find("<circle", at + 1))
    ++dots;
  EXPECT_EQ(dots, 30u);
}

TEST_F(Evolve, ResultsDoNotDependOnTheThreadCount) {
  const fsys::path one = evolve("one", 1), two = evolve("two", 2);
  for (const char* f : {"trial-01/generations.csv", "trial-02/generations.csv", "best.rules", "trials.csv"})
    EXPECT_EQ(read(one / f), read(two / f)) << f;
}

TEST_F(Evolve, AResumedRunEqualsAnUninterruptedOne) {
  const fsys::path whole = evolve("whole", 2);
  const fsys::path cut = evolve("cut", 2, 6);  // killed in the second trial
  EXPECT_FALSE(fsys::exists(cut / "best.rules"));
  run::EvolveOptions o;
  o.resume = cut.string();
  o.threads = 1;
  EXPECT_EQ(run::evolve(o), 0);
  for (const char* f : {"trial-01/generations.csv", "trial-02/generations.csv", "trial-02/checkpoint.txt",
                        "best.rules", "trials.csv"})
    EXPECT_EQ(read(whole / f), read(cut / f)) << f;
}

// Leaders evaluated several times (ga.leaders) resume like any run: the resumed best, evaluated
// again from its seeds, must score the mean it claims.
TEST_F(Evolve, ARunWithLeadersResumesAndEqualsAnUninterruptedOne) {
  std::ofstream((dir_ / "leaders.yaml").string())
      << "base: small.yaml\nga:\n  leaders: 3\n  leader_evaluations: 4\n";
  config_ = (dir_ / "leaders.yaml").string();
  const fsys::path whole = evolve("whole", 2);
  EXPECT_NE(read(whole / "config.yaml").find("leader_evaluations: 4"), std::string::npos);
  const fsys::path cut = evolve("cut", 2, 6);
  run::EvolveOptions o;
  o.resume = cut.string();
  o.threads = 1;
  EXPECT_EQ(run::evolve(o), 0);
  for (const char* f : {"trial-01/generations.csv", "trial-02/generations.csv", "best.rules", "trials.csv"})
    EXPECT_EQ(read(whole / f), read(cut / f)) << f;
}

// Checkpoints are written every few seconds, but Ctrl-C saves the generation that just ended.
TEST_F(Evolve, CtrlCKeepsTheLastFinishedGenerationAndTheRunResumesIdentically) {
  std::ofstream(dir_ / "long.yaml")
      << "name: long\ntrials: 1\nseed: 3\nsnapshots: []\n"
         "ga:\n  population: 30\n  generations: 600\n  target_fitness: 0\n"
         "player:\n  mode: emulation\n  actions: [Turn, Dash, Kick, GoToBall]\n";
  const fsys::path cut = dir_ / "cut";
  rcss::ChildProcess job({FS_TRAINER_BINARY, "evolve", "--config", (dir_ / "long.yaml").string(), "--out",
                          cut.string(), "--threads", "2"},
                         {}, dir_, "cut.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fsys::exists(cut / "trial-01/checkpoint.txt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // some generations past the first checkpoint
  ASSERT_EQ(::kill(job.pid(), SIGINT), 0);
  EXPECT_EQ(job.wait(std::chrono::seconds(30)), std::optional<int>(130)) << job.log();
  const std::string log = job.log();
  ASSERT_NE(log.find("interrupted; the last finished generation is kept; resume with --resume"),
            std::string::npos)
      << log;
  ASSERT_FALSE(fsys::exists(cut / "best.rules")) << "the run ended before Ctrl-C";
  // The last progress line names the generation the checkpoint holds.
  const auto at = log.rfind("  generation ");  // as in "trial 1/1  generation 37/600"
  ASSERT_NE(at, std::string::npos) << log;
  const int last = std::stoi(log.substr(at + 13));
  const std::string csv = read(cut / "trial-01/generations.csv");
  EXPECT_GT(last, 1);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), last + 1) << log;  // a header and a row each

  run::EvolveOptions o;
  o.resume = cut.string();
  EXPECT_EQ(run::evolve(o), 0);
  o = {};
  o.config = (dir_ / "long.yaml").string();
  o.out = (dir_ / "whole").string();
  EXPECT_EQ(run::evolve(o), 0);
  for (const char* f : {"trial-01/generations.csv", "trial-01/checkpoint.txt", "best.rules", "trials.csv"})
    EXPECT_EQ(read(dir_ / "whole" / f), read(cut / f)) << f;
}

TEST_F(Evolve, SeedsFromAnEarlierRunStartThePopulation) {
  const fsys::path source = evolve("source", 2);
  run::EvolveOptions o;
  o.config = config_;
  o.seed_from = {source.string()};
  o.copies = 3;
  auto seeded = [&](const std::string& name, int stop_after) {
    o.out = (dir_ / name).string();
    o.stop_after = stop_after;
    EXPECT_EQ(run::evolve(o), 0);
    return dir_ / name;
  };
  const fsys::path whole = seeded("seeded", 0);
  ASSERT_TRUE(fsys::exists(whole / "seeds/01.rules"));
  EXPECT_NE(read(whole / "seeds.txt").find("trial-01/best.rules"), std::string::npos);
  const experiment::Experiment e = experiment::load_experiment((whole / "config.yaml").string());
  const auto seeds = run_folder::recorded_seeds(whole, experiment::player_profile(e));
  ASSERT_FALSE(seeds.empty());
  EXPECT_EQ(seeds[0], brain::load_rules((source / "trial-01/best.rules").string()));
  // The first population holds each seed three times, then random rule sets.
  EXPECT_EQ(e.seed_copies, 3);
  const ga::Evolution evo(e.ga, e.skills, 1, run_folder::seed_population(seeds, e.seed_copies));
  for (std::size_t i = 0; i < 3 * seeds.size(); ++i)
    EXPECT_EQ(ga::decode(evo.population()[i].chromosome), seeds[i / 3]);
  // A seeded run resumes like any other.
  const fsys::path cut = seeded("cut", 5);
  run::EvolveOptions r;
  r.resume = cut.string();
  EXPECT_EQ(run::evolve(r), 0);
  EXPECT_EQ(read(whole / "trials.csv"), read(cut / "trials.csv"));
  EXPECT_EQ(read(whole / "trial-02/generations.csv"), read(cut / "trial-02/generations.csv"));
}

// Without --copies the experiment's seeding.copies holds (thesis Table 9's configs set it).
TEST_F(Evolve, TheExperimentsSeedCopiesHoldWithoutTheOption) {
  const fsys::path source = evolve("source", 2);
  std::ofstream(dir_ / "copies.yaml") << "base: " << config_ << "\nname: copies\nseeding:\n  copies: 2\n";
  run::EvolveOptions o;
  o.config = (dir_ / "copies.yaml").string();
  o.seed_from = {source.string()};
  o.out = (dir_ / "seeded").string();
  EXPECT_EQ(run::evolve(o), 0);
  EXPECT_EQ(experiment::load_experiment((dir_ / "seeded/config.yaml").string()).seed_copies, 2);
}

TEST_F(Evolve, ACorruptCheckpointIsAClearError) {
  const fsys::path cut = evolve("cut", 2, 2);
  const fsys::path cp = cut / "trial-01/checkpoint.txt";
  std::string text = read(cp);
  text[text.size() / 2] = text[text.size() / 2] == 'a' ? 'b' : 'a';
  std::ofstream(cp, std::ios::binary) << text;
  run::EvolveOptions o;
  o.resume = cut.string();
  try {
    run::evolve(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.txt: bad checkpoint: checksum mismatch"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(cp, std::ios::binary) << text.substr(0, text.size() / 3);
  try {
    run::evolve(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad checkpoint"), std::string::npos) << e.what();
  }
}

// The message of resuming `dir`, or "" when it resumes.
std::string resume_error(const fsys::path& dir) {
  run::EvolveOptions o;
  o.resume = dir.string();
  return test_support::error_of([&] { run::evolve(o); });
}

// A checkpoint edited by hand and signed again, as a hostile or careless user could.
void resign(const fsys::path& cp, const std::function<void(std::string&)>& edit) {
  std::string text = read(cp);
  text = text.substr(0, text.rfind("checksum "));
  edit(text);
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ofstream(cp, std::ios::binary) << text << "checksum " << h << "\n";
}

TEST_F(Evolve, AResumeRefusesAFolderThatNoLongerMatches) {
  const fsys::path cut = evolve("cut", 2, 2);
  // an edited setting
  const std::string config = read(cut / "config.yaml");
  std::string edited = config;
  edited.replace(edited.find("seed: 5"), 7, "seed: 6");
  std::ofstream(cut / "config.yaml", std::ios::binary) << edited;
  std::string error = resume_error(cut);
  EXPECT_NE(
      error.find("trial-01/checkpoint.txt: the run's settings changed since this checkpoint: config.yaml "
                 "line 5 had 'seed: 5', now 'seed: 6'"),
      std::string::npos)
      << error;
  std::ofstream(cut / "config.yaml", std::ios::binary) << config + "# a note\n";  // one line more
  error = resume_error(cut);
  EXPECT_NE(
      error.find("config.yaml line " + std::to_string(std::count(config.begin(), config.end(), '\n') + 1) +
                 " had nothing, now '# a note'"),
      std::string::npos)
      << error;
  std::ofstream(cut / "config.yaml", std::ios::binary) << config;
  EXPECT_EQ(resume_error(cut), "");  // the folder as it was resumes
  // one trial's checkpoint copied into another (trial 1 finished, trial 2 not yet begun)
  const fsys::path copied = evolve("copied", 2);
  fsys::remove(copied / "trials.csv");
  fsys::remove(copied / "trial-02/best.rules");
  fsys::copy_file(copied / "trial-01/checkpoint.txt", copied / "trial-02/checkpoint.txt",
                  fsys::copy_options::overwrite_existing);
  error = resume_error(copied);
  EXPECT_NE(error.find("trial-02/checkpoint.txt: belongs to trial 1 of its run, not trial 2"),
            std::string::npos)
      << error;
}

TEST_F(Evolve, CheckpointFieldsAreRangeChecked) {
  const fsys::path cut = evolve("cut", 2, 2);
  const fsys::path cp = cut / "trial-01/checkpoint.txt";
  const std::string good = read(cp);
  const auto replace_line = [](const std::string& key, const std::string& with) {
    return [=](std::string& text) {
      const auto at = text.find("\n" + key + " ") + 1;
      text.replace(at, text.find('\n', at) - at, with);
    };
  };
  for (const auto& [key, with, expected] :
       {std::tuple{"generation", "generation 2147483647 1", "generation 2147483647 is outside 0..3"},
        std::tuple{"generation", "generation -7 1", "generation -7 is outside 0..3"},
        std::tuple{"history", "history 0", "history of 0 generations does not fit generation 1"}}) {
    std::ofstream(cp, std::ios::binary) << good;
    resign(cp, replace_line(key, with));
    const std::string error = resume_error(cut);
    EXPECT_NE(error.find(expected), std::string::npos) << with << ": " << error;
  }
}

// Run folders written before checkpoints carried their provenance still resume.
TEST_F(Evolve, CheckpointsWithoutProvenanceStillResume) {
  const fsys::path cut = evolve("cut", 2, 2);
  resign(cut / "trial-01/checkpoint.txt", [](std::string& text) {  // back to format 2
    ASSERT_NE(text.find("\nprovenance "), std::string::npos);
    text = "fuzzy-soccer-checkpoint 2\n" + text.substr(text.find("\nseed ") + 1);
  });
  EXPECT_EQ(resume_error(cut), "");
  EXPECT_EQ(read(cut / "trials.csv"), read(evolve("whole", 2) / "trials.csv"));
}

TEST_F(Evolve, TwoTrainersNeverShareARunFolder) {
  const fsys::path cut = evolve("cut", 2, 2);
  {
    run_folder::FolderLock held(cut);  // as a first `--resume` still running would
    const std::string error = resume_error(cut);
    EXPECT_NE(error.find("in use by another trainer (pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << error;
  }
  EXPECT_EQ(resume_error(cut), "");
}

TEST_F(Evolve, RefusesToOverwriteARun) {
  evolve("a", 2);
  run::EvolveOptions o;
  o.config = config_;
  o.out = (dir_ / "a").string();
  EXPECT_THROW(run::evolve(o), std::runtime_error);
}

void expect_config_error(const fsys::path& dir, const std::string& yaml, const std::string& fragment) {
  const fsys::path p = dir / "bad.yaml";
  std::ofstream(p) << yaml;
  try {
    experiment::load_experiment(p.string());
    FAIL() << yaml;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST_F(Evolve, BadConfigurationsNameTheKey) {
  expect_config_error(dir_, "ga:\n  populaton: 3\n", "bad.yaml:2:14: key 'ga.populaton': unknown key");
  expect_config_error(dir_, "ga:\n  population: 1\n", "key 'ga.population': value 1 is outside [2,");
  expect_config_error(dir_, "ga:\n  selection: best\n", "expected one of roulette, tournament, elitist");
  expect_config_error(dir_, "ga:\n  mutation_rate: 1.5\n", "key 'ga.mutation_rate'");
  expect_config_error(dir_, "fitness:\n  function: speed\n", "key 'fitness.function'");
  expect_config_error(dir_, "player:\n  mode: emulation\n  actions: [Fly]\n", "unknown action 'Fly'");
  expect_config_error(dir_, "simulator: nowhere.yaml\n", "cannot open");
  expect_config_error(dir_, "trials: [1\n", "bad.yaml:");
}

// Hostile settings: a key given twice, a name that climbs out of runs/, and texts full of
// control bytes or megabytes long, which errors show escaped and cut short.
TEST_F(Evolve, HostileSettingsAreLocatedErrors) {
  expect_config_error(dir_, "trials: 2\nseed: 4\ntrials: 3\n", "bad.yaml:3:1: key 'trials' appears twice");
  expect_config_error(dir_, "ga:\n  population: 20\n  population: 30\n",
                      "bad.yaml:3:3: key 'population' appears twice");
  expect_config_error(dir_, "name: ../x\n", "the experiment name '../x' must be");
  // An alias that contains itself, and "billion laughs": refused at once, not walked for ever.
  expect_config_error(dir_, "ga: &x [*x]\n", "a recursive or exploding alias");
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";  // each row ten of the one before
  for (int i = 1; i < 9; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  expect_config_error(dir_, laughs, "a recursive or exploding alias");
  expect_config_error(dir_, "name: /tmp/x\n", "as it names a folder");
  expect_config_error(dir_, "ga:\n  selection: \"\\e[31mred\\x07\"\n", "got '\\x1b[31mred\\x07'");
  const fsys::path p = dir_ / "huge.yaml";
  std::ofstream(p) << "ga:\n  selection: " << std::string(5 << 20, 'x') << "\n";
  try {
    experiment::load_experiment(p.string());
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_LT(std::string(e.what()).size(), 600u);
    EXPECT_NE(std::string(e.what()).find("more bytes]"), std::string::npos);
  }
}

}  // namespace

namespace {

TEST(Experiments, EveryShippedConfigurationLoads) {
  int n = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(test_support::source_path("trainer/configs"))) {
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "series") continue;
    EXPECT_NO_THROW(experiment::load_experiment(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 20);
}

// config.yaml is written by YAML::Emitter: every string key (the server, the files it names) reads
// back unchanged, whatever YAML syntax it holds, and the written file reads back to itself.
TEST(Experiments, StringsWithYamlSyntaxReadBackUnchanged) {
  const test_support::ScratchDir dir("yaml-strings");
  for (const std::string& s : test_support::kYamlHostileStrings) {
    experiment::Experiment e = experiment::default_experiment();
    e.name = "strings";
    experiment::set_environment(e, brain::Environment::RoboCup);
    e.robocup.server = "/opt/" + s + "/bin/rcssserver";
    // The files it names lie beside it, named by the string too (a file name holds no '/' or NUL).
    const std::string membership = s + " membership.yaml", simulator = s + ".yaml", options = s + ".options";
    std::ofstream(dir.path() / membership) << e.membership_text;
    std::ofstream(dir.path() / simulator) << e.simulator_text;
    std::ofstream(dir.path() / options) << e.robocup.options_text;
    const std::string text = experiment::to_yaml(e, membership, simulator, options);
    experiment::Experiment back;
    ASSERT_NO_THROW(back = experiment::parse_experiment(text, (dir.path() / "config.yaml").string()))
        << s << "\n"
        << text;
    EXPECT_EQ(back.robocup.server, e.robocup.server) << text;
    EXPECT_EQ(back.robocup.options_text, e.robocup.options_text) << s;
    EXPECT_EQ(back.setup.player.membership, e.setup.player.membership) << s;
    EXPECT_EQ(experiment::to_yaml(back, membership, simulator, options), text) << s;
    back.robocup.server = s;  // the bare string too
    EXPECT_EQ(experiment::parse_experiment(experiment::to_yaml(back, membership, simulator, options),
                                           (dir.path() / "config.yaml").string())
                  .robocup.server,
              s == "env" ? "" : s);
  }
}

TEST_F(Evolve, ASeriesWritesTheThesisTables) {
  std::ofstream(dir_ / "other.yaml") << "base: small.yaml\nname: other\nfitness:\n  function: goals\n";
  std::ofstream(dir_ / "s.yaml")
      << "name: mine\nrows:\n  - label: Two, kinds\n    experiments: [small.yaml, other.yaml]\n";
  run::SeriesOptions o;
  o.config = (dir_ / "s.yaml").string();
  o.out = (dir_ / "out").string();
  o.trials = 1;
  o.generations = 2;
  EXPECT_EQ(run::series(o), 0);
  const std::string table16 = read(dir_ / "out/mine.md");
  EXPECT_NE(table16.find("| Two, kinds | Avg |"), std::string::npos) << table16;
  const std::string scoring = read(dir_ / "out/mine-scoring.csv");
  EXPECT_NE(scoring.find("\"Two, kinds\",other,"), std::string::npos) << scoring;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out/two-kinds/small/trials.csv"));
  // The valid evaluations are the sum of the goal counts; 30 rule sets x 2 generations at most.
  std::stringstream rows(scoring);
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) {
    std::vector<long long> v;
    std::stringstream cells(line.substr(line.rfind('"') + 2));
    std::string cell;
    std::getline(cells, cell, ',');  // experiment name
    while (std::getline(cells, cell, ',')) v.push_back(std::stoll(cell));
    long long sum = 0;
    for (std::size_t k = 1; k < v.size(); ++k) sum += v[k];
    EXPECT_EQ(v[0], sum);
    EXPECT_LE(v[0], 60);
  }
  // A second call finds the finished runs and only rewrites the tables.
  EXPECT_EQ(run::series(o), 0);
}

TEST(Experiments, BaseExperimentsAreOverridden) {
  const experiment::Experiment e =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter4/population-50.yaml"));
  EXPECT_EQ(e.name, "population-50");
  EXPECT_EQ(e.ga.population, 50);
  EXPECT_EQ(e.ga.generations, 200);
  EXPECT_EQ(e.trials, 10);
  EXPECT_DOUBLE_EQ(e.ga.crossover_probability, 0.8);  // from table5.yaml
  EXPECT_TRUE(e.skills.allows(brain::Action::DribbleTowardGoal));
  const experiment::Experiment lv =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter4/long-view.yaml"));
  EXPECT_DOUBLE_EQ(lv.setup.simulator.view_length, 40.0);
}

// An experiment whose base names itself, or two that name each other, is an error that shows
// the chain (not a stack overflow).
TEST_F(Evolve, CyclesOfBaseExperimentsShowTheChain) {
  std::ofstream(dir_ / "self.yaml") << "base: self.yaml\n";
  std::ofstream(dir_ / "a.yaml") << "base: b.yaml\n";
  std::ofstream(dir_ / "b.yaml") << "trials: 2\nbase: a.yaml\n";
  for (const auto& [file, chain] : {std::pair{"self.yaml", "self.yaml -> " + (dir_ / "self.yaml").string()},
                                    std::pair{"a.yaml", "b.yaml -> " + (dir_ / "a.yaml").string()}}) {
    try {
      experiment::load_experiment((dir_ / file).string());
      FAIL() << file << " loaded";
    } catch (const brain::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("base experiments form a cycle"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(chain), std::string::npos) << e.what();
    }
  }
}

}  // namespace

namespace {

// A checkpoint signed again after an edit is still checked value by value: no run writes a
// fitness outside (0, 1], negative kicks, goals beyond any episode or a chromosome longer than the
// run's maximum, so a resume refuses them, naming the file and line, and publishes nothing.
TEST_F(Evolve, AForgedCheckpointIsRefusedValueByValue) {
  const fsys::path cut = evolve("forged", 2, 2);
  const fsys::path cp = cut / "trial-01/checkpoint.txt";
  const std::string original = read(cp);
  const auto forge = [&](std::size_t token, const std::string& value) {  // of the best's "individual" line
    std::ofstream(cp, std::ios::binary) << original;
    resign(cp, [&](std::string& text) {
      const std::size_t at = text.find("\nindividual ", text.find("\nbest 1 ")) + 1,
                        end = text.find('\n', at);
      std::istringstream line(text.substr(at, end - at));
      std::vector<std::string> t;
      for (std::string w; line >> w;) t.push_back(w);
      t.at(token) = value;
      std::string joined;
      for (const std::string& w : t) joined += (joined.empty() ? "" : " ") + w;
      text.replace(at, end - at, joined);
    });
    return resume_error(cut);
  };
  // individual GENES FITNESS VALID GOALS KICKS TICKS DISTANCE
  EXPECT_NE(forge(2, "-1").find("fitness -1 is outside"), std::string::npos);
  const std::string huge = forge(4, "1e300");
  EXPECT_NE(huge.find(": goals 1"), std::string::npos) << huge;
  EXPECT_NE(huge.find(" is outside 0 to "), std::string::npos) << huge;
  EXPECT_NE(forge(5, "-7").find("kicks -7 is outside"), std::string::npos);
  EXPECT_NE(forge(2, "nan").find("expected fitness"), std::string::npos);
  const std::string long_one = forge(1, "100000");
  EXPECT_NE(long_one.find("a chromosome of 100000 genes, longer than the run's maximum"), std::string::npos)
      << long_one;
  EXPECT_NE(long_one.find("checkpoint.txt: bad checkpoint: "), std::string::npos) << long_one;
  // Values in range that the rule set does not earn: its evaluation again gives it away.
  const std::string flattering = forge(4, "9");
  EXPECT_NE(flattering.find("its best rule set, evaluated again with its seed, scores fitness "),
            std::string::npos)
      << flattering;
  EXPECT_NE(flattering.find(" and 9 goals it claims"), std::string::npos) << flattering;
  std::ofstream(cp, std::ios::binary) << original;
  EXPECT_EQ(resume_error(cut), "");
}

}  // namespace
