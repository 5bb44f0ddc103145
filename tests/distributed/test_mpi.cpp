// `mpirun -n 3 trainer ...` end to end: a run under MPI is the threaded run, byte for byte
// (the folder lock's pid and the walk's timing aside), and a rank that dies stops the job
// with a message naming it and a resume hint, after which the run resumes to the same result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "rcss/server.hpp"
#include "run/evolve.hpp"
#include "support/live_server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fsys = std::filesystem;
using namespace std::chrono_literals;

// Skips without Open MPI; under CI=true, where tools/setup installs it, a skip fails.
#define FS_REQUIRE_MPI()                                                                     \
  if (std::string(FS_MPIEXEC).empty()) {                                                     \
    if (test_support::under_ci()) FAIL() << "CI=true but the trainer was built without MPI"; \
    GTEST_SKIP() << "the trainer was built without Open MPI (tools/setup installs it)";      \
  }

std::string read(const fsys::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// mpirun's arguments for `ranks` ranks of the trainer, on this machine's cores or not.
std::vector<std::string> mpirun(int ranks, const std::vector<std::string>& trainer) {
  std::vector<std::string> a{FS_MPIEXEC};
  if (::geteuid() == 0) a.push_back("--allow-run-as-root");  // Open MPI refuses root without it
  a.insert(a.end(), {"--oversubscribe", "-n", std::to_string(ranks), FS_TRAINER_BINARY});
  a.insert(a.end(), trainer.begin(), trainer.end());
  return a;
}

// The environment of mpirun and its ranks, with `name` set to `value`. Open MPI leaves its own
// allocations to the process's exit, which LeakSanitizer would report in every rank, so leak
// checks are off there (address and undefined-behaviour checks stay on); our code in the ranks
// is leak-checked in process by the other tests.
std::vector<std::string> mpi_environment(const std::string& name = "FS_UNUSED",
                                         const std::string& value = "") {
  std::vector<std::string> env = rcss::environment_with(name, value);
  for (std::string& v : env)
    if (v.rfind("ASAN_OPTIONS=", 0) == 0) v += ":detect_leaks=0";
  return env;
}

struct Finished {
  std::optional<int> code;
  std::string log;
};

Finished run(const std::vector<std::string>& args, const fsys::path& dir, const std::string& log) {
  rcss::ChildProcess p(args, mpi_environment(), dir, log);
  Finished f;
  f.code = p.wait(300s);
  f.log = p.log();
  return f;
}

// Every file of two folders, by relative path, except those named in `skip`.
void expect_same_folders(const fsys::path& a, const fsys::path& b, const std::set<std::string>& skip = {}) {
  std::set<std::string> files_a, files_b;
  for (const auto& [root, files] : {std::pair{a, &files_a}, std::pair{b, &files_b}})
    for (const auto& entry : fsys::recursive_directory_iterator(root))
      if (entry.is_regular_file()) {
        const std::string rel = fsys::relative(entry.path(), root).string();
        if (!skip.count(entry.path().filename().string())) files->insert(rel);
      }
  EXPECT_EQ(files_a, files_b);
  EXPECT_GT(files_a.size(), 3u);
  for (const std::string& f : files_a)
    if (files_b.count(f)) {
      EXPECT_EQ(read(a / f), read(b / f)) << f;
    }
}

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    // Table 5's GA (200 rule sets, 25 generations) over three trials.
    std::ofstream(dir_ / "table5-sized.yaml")
        << "base: " << test_support::source_path("trainer/configs/chapter4/table5.yaml")
        << "\ntrials: 3\nseed: 11\nsnapshots: [5]\nga:\n  target_fitness: 0\n";
  }
  std::string config() const { return (dir_ / "table5-sized.yaml").string(); }
  fsys::path threaded(const std::string& name) {
    run::EvolveOptions o;
    o.config = config();
    o.out = (dir_ / name).string();
    o.threads = 2;
    EXPECT_EQ(run::evolve(o), 0);
    return dir_ / name;
  }

  test_support::ScratchDir scratch_{"mpi-test"};
  fsys::path dir_ = scratch_.path();
};

TEST_F(Mpi, ATable5SizedEvolveEqualsTheThreadedRun) {
  FS_REQUIRE_MPI();
  const fsys::path mpi = dir_ / "mpi";
  const Finished f = run(mpirun(3, {"evolve", "--config", config(), "--out", mpi.string(), "--threads", "1"}),
                         dir_, "mpi.log");
  ASSERT_EQ(f.code, std::optional<int>(0)) << f.log;
  // Progress comes from rank 0 alone, with each rank's evaluation rate.
  EXPECT_NE(f.log.find("evaluations/s by rank: 0:"), std::string::npos) << f.log;
  EXPECT_NE(f.log.find(" 2:"), std::string::npos) << f.log;
  EXPECT_EQ(f.log.find("run folder:"), f.log.rfind("run folder:")) << f.log;
  expect_same_folders(threaded("threads"), mpi, {".lock"});
}

TEST_F(Mpi, ASeriesAndAWalkEqualTheirThreadedRuns) {
  FS_REQUIRE_MPI();
  const std::string series = test_support::source_path("trainer/configs/chapter6/series/table14.yaml");
  const std::vector<std::string> series_args{"series", "--config",      series, "--trials",
                                             "2",      "--generations", "3"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const Finished t =
      run(with({FS_TRAINER_BINARY}, with(series_args, {"--out", (dir_ / "st").string()})), dir_, "st.log");
  ASSERT_EQ(t.code, std::optional<int>(0)) << t.log;
  const Finished m =
      run(mpirun(3, with(series_args, {"--out", (dir_ / "sm").string(), "--threads", "1"})), dir_, "sm.log");
  ASSERT_EQ(m.code, std::optional<int>(0)) << m.log;
  expect_same_folders(dir_ / "st", dir_ / "sm", {".lock"});

  // Two stretches of points per walk, so that more than one batch is farmed out.
  const std::vector<std::string> walk_args{
      "walk",    "--config", test_support::source_path("trainer/configs/chapter7/exp01.yaml"),
      "--walks", "3",        "--steps",
      "2500",    "--seed",   "4"};
  const Finished wt =
      run(with({FS_TRAINER_BINARY}, with(walk_args, {"--out", (dir_ / "wt").string()})), dir_, "wt.log");
  ASSERT_EQ(wt.code, std::optional<int>(0)) << wt.log;
  const Finished wm =
      run(mpirun(3, with(walk_args, {"--out", (dir_ / "wm").string(), "--threads", "1"})), dir_, "wm.log");
  ASSERT_EQ(wm.code, std::optional<int>(0)) << wm.log;
  expect_same_folders(dir_ / "wt", dir_ / "wm", {"summary.md"});  // its third line gives the seconds
  const auto without_seconds = [](std::string md) {               // "3 walks of 2500 points, seed 4, 0.41 s."
    const std::size_t at = md.find(", seed 4, ");
    return md.erase(at, md.find(" s.\n", at) - at);
  };
  EXPECT_EQ(without_seconds(read(dir_ / "wt/summary.md")), without_seconds(read(dir_ / "wm/summary.md")));
}

// The ranks of a running mpirun, by /proc: the children it started, each with its rank.
pid_t rank_pid(pid_t mpirun, int rank) {
  for (const auto& task : fsys::directory_iterator(test_support::proc_dir(mpirun) / "task")) {
    std::ifstream children(task.path() / "children");
    for (pid_t child; children >> child;) {
      std::ifstream environ(test_support::proc_dir(child) / "environ", std::ios::binary);
      for (std::string v; std::getline(environ, v, '\0');)
        if (v == "OMPI_COMM_WORLD_RANK=" + std::to_string(rank)) return child;
    }
  }
  return -1;
}

TEST_F(Mpi, AKilledWorkerStopsTheRunWhichThenResumesIdentically) {
  FS_REQUIRE_MPI();
  const fsys::path cut = dir_ / "cut";
  rcss::ChildProcess job(mpirun(3, {"evolve", "--config", config(), "--out", cut.string(), "--threads", "1"}),
                         mpi_environment(), dir_, "cut.log");
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (!fsys::exists(cut / "trial-01/checkpoint.txt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  const pid_t worker = rank_pid(job.pid(), 2);
  ASSERT_GT(worker, 0) << job.log();
  ASSERT_EQ(::kill(worker, SIGKILL), 0);
  const std::optional<int> code = job.wait(60s);
  const std::string log = job.log();
  EXPECT_NE(code, std::optional<int>(0)) << log;
  EXPECT_FALSE(fsys::exists(cut / "best.rules")) << "the run ended before the kill: " << log;
  // mpirun names the rank and its host; rank 0 says how to go on.
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  EXPECT_NE(log.find("rank 2"), std::string::npos) << log;
  EXPECT_NE(log.find(host), std::string::npos) << log;
  // Rank 0's own "resume with --resume DIR" can be lost when mpirun stops forwarding output
  // as it ends the job; its first line gives the same hint.
  EXPECT_NE(log.find("continue it with --resume " + cut.string()), std::string::npos) << log;

  // Resumed without MPI, it completes as the uninterrupted run.
  const Finished resumed = run({FS_TRAINER_BINARY, "evolve", "--resume", cut.string()}, dir_, "resume.log");
  ASSERT_EQ(resumed.code, std::optional<int>(0)) << resumed.log;
  expect_same_folders(threaded("whole"), cut, {".lock"});
}

// The last generation a progress line of `log` reports, or 0.
int last_logged_generation(const std::string& log) {
  const std::size_t at = log.rfind(" generation ");
  return at == std::string::npos ? 0 : std::atoi(log.c_str() + at + 12);
}

// Ctrl-C to mpirun: Open MPI sends the ranks SIGCONT, SIGTERM a second later and SIGKILL a
// second after that, and rank 0 is not always alive to save at SIGTERM. It saves from the
// SIGCONT on, so every generation it finished is kept, and the run resumes from there.
TEST_F(Mpi, CtrlCToMpirunKeepsEveryFinishedGeneration) {
  FS_REQUIRE_MPI();
  std::ofstream(dir_ / "long.yaml")
      << "base: " << test_support::source_path("trainer/configs/chapter4/table5.yaml")
      << "\ntrials: 1\nseed: 11\nga:\n  population: 400\n  generations: 5000\n  "
         "target_fitness: 0\n";
  const fsys::path cut = dir_ / "ctrl-c";
  rcss::ChildProcess job(mpirun(2, {"evolve", "--config", (dir_ / "long.yaml").string(), "--out",
                                    cut.string(), "--threads", "1"}),
                         mpi_environment(), dir_, "ctrl-c.log");
  // Well past the first checkpoint, and well within the next one that the interval would make.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (last_logged_generation(job.log()) < 8 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(10ms);
  ASSERT_GE(last_logged_generation(job.log()), 8) << job.log();
  ASSERT_EQ(::kill(job.pid(), SIGINT), 0);
  const std::optional<int> code = job.wait(60s);
  const std::string log = job.log();
  EXPECT_TRUE(code.has_value()) << log;  // mpirun's own status is 1 for a job it ended
  EXPECT_FALSE(fsys::exists(cut / "best.rules")) << "the run ended before Ctrl-C: " << log;
  EXPECT_NE(log.find("SIGCONT, which mpirun sends before it ends a job"), std::string::npos) << log;

  // generations.csv: a header, then one row a saved generation.
  const auto rows = [&] {
    std::istringstream csv(read(cut / "trial-01/generations.csv"));
    int n = -1;
    for (std::string line; std::getline(csv, line);) ++n;
    return n;
  };
  const int kept = rows();
  EXPECT_GE(kept, last_logged_generation(log)) << log;

  // It resumes from the last generation kept.
  run::EvolveOptions o;
  o.resume = cut.string();
  o.stop_after = 1;
  ASSERT_EQ(run::evolve(o), 0);
  EXPECT_EQ(rows(), kept + 1);
}

}  // namespace

namespace {

// The evaluations per second that the last progress line gives rank `rank`.
double rate_of(const std::string& log, int rank) {
  const std::size_t line = log.rfind("evaluations/s by rank:");
  if (line == std::string::npos) return -1;
  const std::size_t at = log.find(" " + std::to_string(rank) + ":", line);
  return at == std::string::npos ? -1 : std::stod(log.substr(at + 3));
}

// On rcssserver, each rank plays on servers of its own, and the run folder records every
// episode wherever it was played.
TEST_F(Mpi, RoboCupRanksPlayOnServersOfTheirOwn) {
  FS_REQUIRE_MPI();
  FS_REQUIRE_LIVE_SERVER(binary);
  std::ofstream(dir_ / "small.yaml") << "base: "
                                     << test_support::source_path(
                                            "trainer/configs/chapter5/compare-random.yaml")
                                     << "\ntrials: 1\nga:\n  population: 6\n  generations: 2\nrobocup:\n  "
                                        "max_cycles: 300\n";
  const fsys::path out = dir_ / "robocup";
  rcss::ChildProcess job(mpirun(2, {"evolve", "--config", (dir_ / "small.yaml").string(), "--out",
                                    out.string(), "--threads", "1"}),
                         mpi_environment("RCSSSERVER", binary), dir_, "robocup.log");
  ASSERT_EQ(job.wait(120s), std::optional<int>(0)) << job.log();
  EXPECT_GT(rate_of(job.log(), 0), 0) << job.log();
  EXPECT_GT(rate_of(job.log(), 1), 0) << job.log();
  std::istringstream episodes(read(out / "trial-01/episodes.csv"));
  int rows[2] = {0, 0};
  std::string line;
  std::getline(episodes, line);
  while (std::getline(episodes, line)) ++rows[line.at(0) - '0'];
  EXPECT_EQ(rows[0], 6);
  EXPECT_EQ(rows[1], 6);
  EXPECT_TRUE(fsys::exists(out / "best.rules"));
}

// A worker that cannot build its evaluator (here: no rcssserver on its node) stops the run
// with an error that names its rank and host.
TEST_F(Mpi, AWorkersErrorNamesItsRankAndHost) {
  FS_REQUIRE_MPI();
  FS_REQUIRE_LIVE_SERVER(binary);
  const std::vector<std::string> trainer{
      "evolve",
      "--config",
      test_support::source_path("trainer/configs/chapter5/compare-random.yaml"),
      "--out",
      (dir_ / "run").string(),
      "--threads",
      "1"};
  std::vector<std::string> args = mpirun(1, trainer);  // then the second rank, with its own RCSSSERVER
  args.insert(args.end(),
              {":", "-x", "RCSSSERVER=" + (dir_ / "no-server").string(), "-n", "1", FS_TRAINER_BINARY});
  args.insert(args.end(), trainer.begin(), trainer.end());
  rcss::ChildProcess job(args, mpi_environment("RCSSSERVER", binary), dir_, "failing.log");
  const Finished f{job.wait(60s), job.log()};
  EXPECT_EQ(f.code, std::optional<int>(1)) << f.log;
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  EXPECT_NE(f.log.find("trainer: error: rank 1 (host " + std::string(host) + ", pid "), std::string::npos)
      << f.log;
  EXPECT_NE(f.log.find("no-server"), std::string::npos) << f.log;
}

}  // namespace
