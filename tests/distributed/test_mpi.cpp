// `mpirun -n 3 trainer ...` end to end: a run under MPI is the threaded run, byte for byte
// (the folder lock's pid and the walk's timing aside), and a rank that dies stops the job
// with a message naming it and a resume hint, after which the run resumes to the same result.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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
// Whether the run folder's lock is free within `limit`: mpirun's SIGKILL tears a rank down after
// mpirun itself has gone, and the rank's lock goes with it.
bool unlocked_within(const fsys::path& dir, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  do {
    const int fd = ::open((dir / ".lock").c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return true;
    const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);  // releases it again
    if (free) return true;
    std::this_thread::sleep_for(50ms);
  } while (std::chrono::steady_clock::now() < deadline);
  return false;
}

pid_t rank_pid(pid_t mpirun, int rank) {
  for (const auto& task : fsys::directory_iterator(test_support::proc_dir(mpirun) / "task")) {
    std::ifstream children(task.path() / "children");
    for (pid_t child; children >> child;) {
      std::istringstream environ(test_support::proc_text(test_support::proc_dir(child) / "environ"));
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
  const pid_t rank0 = rank_pid(job.pid(), 0);
  ASSERT_EQ(::kill(job.pid(), SIGINT), 0);
  const std::optional<int> code = job.wait(60s);
  // mpirun's SIGKILL may still be tearing rank 0 down (slowly under ASan), lock and all
  EXPECT_TRUE(rank0 <= 0 || test_support::gone_within(rank0, 20s));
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
  ASSERT_TRUE(unlocked_within(cut, 30s)) << "rank 0 still holds the run folder";
  run::EvolveOptions o;
  o.resume = cut.string();
  o.stop_after = 1;
  ASSERT_EQ(run::evolve(o), 0);
  // A SIGKILL between the checkpoint and generations.csv (saved in that order) leaves the table a
  // generation behind the checkpoint, whose history the resume writes back: one row more then.
  const int after = rows();
  EXPECT_TRUE(after == kept + 1 || after == kept + 2)
      << after << " rows after the resume, " << kept << " before";
}

}  // namespace

namespace {

// The processes named `comm` whose command line holds `arg` that descend from `root`.
std::vector<pid_t> descendants(pid_t root, const std::string& comm, const std::string& arg) {
  std::vector<pid_t> found;
  for (const auto& entry : fsys::directory_iterator(test_support::kProc)) {
    const std::string id = entry.path().filename().string();
    if (id.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string c = test_support::proc_text(entry.path() / "comm");
    const std::string args = test_support::proc_text(entry.path() / "cmdline");
    if (c != comm + "\n" || args.find(arg) == std::string::npos) continue;
    pid_t p = std::stoi(id);
    for (int depth = 0; depth < 16 && p > 1 && p != root; ++depth) {
      std::ifstream stat(test_support::proc_dir(p) / "stat");
      std::string pid_field, comm_field, state;
      if (!(stat >> pid_field >> comm_field >> state >> p)) p = 0;
    }
    if (p == root) found.push_back(std::stoi(id));
  }
  return found;
}

// The rcssserver processes serving a pitch (not a --version probe) that descend from `root`.
std::vector<pid_t> serving_descendants(pid_t root) {
  return descendants(root, "rcssserver", "server::port=");
}

std::string net_namespace(pid_t pid) {
  std::error_code ec;
  return fsys::read_symlink(test_support::proc_dir(pid) / "ns" / "net", ec).string();
}

// The network interfaces that `pid` sees.
std::vector<std::string> interfaces(pid_t pid) {
  std::vector<std::string> names;
  std::ifstream dev(test_support::proc_dir(pid) / "net" / "dev");
  std::string line;
  for (int skip = 0; skip < 2; ++skip) std::getline(dev, line);
  while (std::getline(dev, line)) {
    const std::size_t start = line.find_first_not_of(' ');
    names.push_back(line.substr(start, line.find(':') - start));
  }
  return names;
}

// The evaluations per second that the last progress line gives rank `rank`.
double rate_of(const std::string& log, int rank) {
  const std::size_t line = log.rfind("evaluations/s by rank:");
  if (line == std::string::npos) return -1;
  const std::size_t at = log.find(" " + std::to_string(rank) + ":", line);
  return at == std::string::npos ? -1 : std::stod(log.substr(at + 3));
}

// A RoboCup run of 6 rule sets for 2 generations, episodes of at most 300 cycles.
void write_small_robocup(const fsys::path& file) {
  std::ofstream(file) << "base: " << test_support::source_path("trainer/configs/chapter5/compare-random.yaml")
                      << "\ntrials: 1\nga:\n  population: 6\n  generations: 2\nrobocup:\n  max_cycles: 300\n";
}

// Both ranks evaluated, and episodes.csv holds the 6 episodes of each generation.
void expect_both_ranks_played(const std::string& log, const fsys::path& out) {
  EXPECT_GT(rate_of(log, 0), 0) << log;
  EXPECT_GT(rate_of(log, 1), 0) << log;
  std::istringstream episodes(read(out / "trial-01/episodes.csv"));
  int per_generation[2] = {0, 0};
  std::string line;
  std::getline(episodes, line);
  while (std::getline(episodes, line)) ++per_generation[line.at(0) - '0'];
  EXPECT_EQ(per_generation[0], 6);
  EXPECT_EQ(per_generation[1], 6);
}

// On rcssserver, each rank plays on servers of its own, and the run folder records every
// episode wherever it was played.
TEST_F(Mpi, RoboCupRanksPlayOnServersOfTheirOwn) {
  FS_REQUIRE_MPI();
  FS_REQUIRE_LIVE_SERVER(binary);
  write_small_robocup(dir_ / "small.yaml");
  const fsys::path out = dir_ / "robocup";
  rcss::ChildProcess job(mpirun(2, {"evolve", "--config", (dir_ / "small.yaml").string(), "--out",
                                    out.string(), "--threads", "1"}),
                         mpi_environment("RCSSSERVER", binary), dir_, "robocup.log");
  // Each rank's server sits in a network namespace of the rank's own, with loopback only.
  std::map<pid_t, std::pair<std::string, std::vector<std::string>>> servers;  // namespace, interfaces
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (servers.size() < 2 && !job.wait(20ms) && std::chrono::steady_clock::now() < deadline)
    for (pid_t s : serving_descendants(job.pid()))
      if (!servers.count(s)) servers[s] = {net_namespace(s), interfaces(s)};
  ASSERT_EQ(job.wait(120s), std::optional<int>(0)) << job.log();
  ASSERT_EQ(servers.size(), 2u) << job.log();
  EXPECT_NE(servers.begin()->second.first, std::next(servers.begin())->second.first);
  for (const auto& [pid, seen] : servers) {
    EXPECT_NE(seen.first, net_namespace(0)) << "server " << pid << " shares the host's network";
    EXPECT_EQ(seen.second, std::vector<std::string>{"lo"}) << pid;
  }
  EXPECT_NE(read(out / "rcssserver.txt").find("a network namespace of its own for each rank's servers"),
            std::string::npos);
  expect_both_ranks_played(job.log(), out);
  EXPECT_TRUE(fsys::exists(out / "best.rules"));
}

// Against helios-base's goalkeeper and defender, each rank's pitch starts opponents of its own
// beside its server; every episode ends as an attack ends, and no opponent outlives the run.
TEST_F(Mpi, RanksPlayAttacksAgainstHeliosBaseOnPitchesOfTheirOwn) {
  FS_REQUIRE_MPI();
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  std::ofstream(dir_ / "attack.yaml")
      << "base: " << test_support::source_path("trainer/configs/opponents/keeper-defender.yaml")
      << "\ntrials: 1\nga:\n  population: 6\n  generations: 2\nfitness:\n  games: 1\n";
  std::vector<std::string> env = mpi_environment("RCSSSERVER", binary);
  std::erase_if(env, [](const std::string& v) { return v.rfind("HELIOS=", 0) == 0; });
  env.push_back("HELIOS=" + helios);
  const fsys::path out = dir_ / "attack";
  rcss::ChildProcess job(mpirun(2, {"evolve", "--config", (dir_ / "attack.yaml").string(), "--out",
                                    out.string(), "--threads", "1"}),
                         env, dir_, "attack.log");
  std::set<pid_t> servers, opponents;
  const auto deadline = std::chrono::steady_clock::now() + 180s;
  while (!job.wait(20ms) && std::chrono::steady_clock::now() < deadline) {
    for (pid_t s : serving_descendants(job.pid())) servers.insert(s);
    for (pid_t o : descendants(job.pid(), "sample_player", "-t")) opponents.insert(o);
  }
  ASSERT_EQ(job.wait(60s), std::optional<int>(0)) << job.log();
  EXPECT_EQ(servers.size(), 2u) << job.log();
  EXPECT_GE(opponents.size(), 4u) << job.log();  // a goalkeeper and a defender on each rank's pitch
  expect_both_ranks_played(job.log(), out);
  std::istringstream episodes(read(out / "trial-01/episodes.csv"));
  std::string line;
  std::getline(episodes, line);
  const std::set<std::string> attack_ends{"target_goals", "ball_out", "time_up",    "idle",
                                          "caught",       "lost",     "out_of_half"};
  const std::size_t column =
      static_cast<std::size_t>(std::count(line.begin(), line.begin() + line.find(",end"), ',') + 1);
  while (std::getline(episodes, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    EXPECT_TRUE(attack_ends.count(cell)) << line;
  }
  for (pid_t o : opponents)
    EXPECT_TRUE(test_support::gone_within(o, 10s)) << "opponent " << o << " outlived the run";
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

// The executable `name` in the folders of PATH (root's holds the sbin ones), or "".
std::string on_path(const std::string& name) {
  std::istringstream dirs(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fsys::path(d) / name).c_str(), X_OK) == 0)
      return (fsys::path(d) / name).string();
  return {};
}

// Two nodes, stood in for by two network namespaces joined by a virtual Ethernet pair: mpirun
// runs in one and starts the second rank in the other through an rsh agent that enters it
// (where ssh would log in), and MPI's messages go over TCP between the two. Needs root and
// iproute2's `ip`.
class TwoNodes : public Mpi {
 protected:
  void SetUp() override {
    Mpi::SetUp();
    ip_ = on_path("ip");
    if (::geteuid() != 0 || ip_.empty() || std::system((ip_ + " netns list >/dev/null 2>&1").c_str()) != 0) {
      if (test_support::under_ci()) FAIL() << "CI=true, but this is not root with iproute2's ip";
      GTEST_SKIP() << "needs root and iproute2's ip to make network namespaces";
    }
    const std::string tag = std::to_string(::getpid() % 100000);
    a_ = "fs-node-a-" + tag;
    b_ = "fs-node-b-" + tag;
    subnet_ = "10.231." + std::to_string(::getpid() % 250);
    const std::string va = "fsva" + tag, vb = "fsvb" + tag;
    for (const std::string& c :
         {"netns add " + a_, "netns add " + b_, "link add " + va + " type veth peer name " + vb,
          "link set " + va + " netns " + a_, "link set " + vb + " netns " + b_,
          "-n " + a_ + " addr add " + subnet_ + ".1/24 dev " + va,
          "-n " + b_ + " addr add " + subnet_ + ".2/24 dev " + vb, "-n " + a_ + " link set " + va + " up",
          "-n " + b_ + " link set " + vb + " up", "-n " + a_ + " link set lo up",
          "-n " + b_ + " link set lo up"})
      ASSERT_EQ(std::system((ip_ + " " + c).c_str()), 0) << c;
    std::ofstream(dir_ / "enter-node")
        << "#!/bin/sh\n# mpirun's rsh agent: HOST COMMAND... runs COMMAND in namespace HOST\n"
           "host=\"$1\"; shift\nexec "
        << ip_ << " netns exec \"$host\" sh -c \"$*\"\n";
    fsys::permissions(dir_ / "enter-node", fsys::perms::owner_all);
  }
  void TearDown() override {
    for (const std::string& ns : {a_, b_})
      if (!ns.empty()) std::system((ip_ + " netns del " + ns + " 2>/dev/null").c_str());  // and the veth pair
  }
  // mpirun in the first namespace with one rank there and one in the second, over TCP only.
  std::vector<std::string> two_node_mpirun(const std::vector<std::string>& trainer) const {
    const std::string subnet = subnet_ + ".0/24";
    std::vector<std::string> a{ip_,        "netns",
                               "exec",     a_,
                               FS_MPIEXEC, "--allow-run-as-root",
                               "--host",   "localhost:1," + b_ + ":1",
                               "-n",       "2",
                               "-x",       "RCSSSERVER"};
    for (const std::string& mca :
         {"plm_rsh_agent=" + (dir_ / "enter-node").string(), std::string("btl=tcp,self"),
          "btl_tcp_if_include=" + subnet, "oob_tcp_if_include=" + subnet}) {
      const std::size_t eq = mca.find('=');
      a.insert(a.end(), {"--mca", mca.substr(0, eq), mca.substr(eq + 1)});
    }
    a.push_back(FS_TRAINER_BINARY);
    a.insert(a.end(), trainer.begin(), trainer.end());
    return a;
  }
  // A named namespace as /proc names it (ip keeps it bound at /run/netns/NAME).
  static std::string node_namespace(const std::string& name) {
    struct stat st {};
    return ::stat(("/run/netns/" + name).c_str(), &st) == 0 ? "net:[" + std::to_string(st.st_ino) + "]" : "";
  }
  std::string ip_, a_, b_, subnet_;
};

TEST_F(TwoNodes, ASimpleSoccerRunEqualsTheThreadedRun) {
  FS_REQUIRE_MPI();
  const fsys::path mpi = dir_ / "two-nodes";
  const Finished f =
      run(two_node_mpirun({"evolve", "--config", config(), "--out", mpi.string(), "--threads", "1"}), dir_,
          "two-nodes.log");
  ASSERT_EQ(f.code, std::optional<int>(0)) << f.log;
  EXPECT_GT(rate_of(f.log, 0), 0) << f.log;
  EXPECT_GT(rate_of(f.log, 1), 0) << f.log;
  expect_same_folders(threaded("threads"), mpi, {".lock"});
}

TEST_F(TwoNodes, ARoboCupRunPlaysOnBothNodes) {
  FS_REQUIRE_MPI();
  FS_REQUIRE_LIVE_SERVER(binary);
  write_small_robocup(dir_ / "small.yaml");
  const fsys::path out = dir_ / "robocup";
  rcss::ChildProcess job(two_node_mpirun({"evolve", "--config", (dir_ / "small.yaml").string(), "--out",
                                          out.string(), "--threads", "1"}),
                         mpi_environment("RCSSSERVER", binary), dir_, "robocup.log");
  std::map<pid_t, std::string> rank_of_server;  // rcssserver pid: the namespace its rank runs in
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (rank_of_server.size() < 2 && !job.wait(20ms) && std::chrono::steady_clock::now() < deadline)
    for (pid_t s : serving_descendants(job.pid()))
      if (!rank_of_server.count(s)) rank_of_server[s] = net_namespace(s);
  ASSERT_EQ(job.wait(120s), std::optional<int>(0)) << job.log();
  expect_both_ranks_played(job.log(), out);
  // Neither node's servers share its network: each sits in a namespace with loopback only.
  ASSERT_EQ(rank_of_server.size(), 2u) << job.log();
  for (const auto& [pid, ns] : rank_of_server) {
    EXPECT_NE(ns, net_namespace(0)) << pid;
    EXPECT_NE(ns, node_namespace(a_)) << "server " << pid << " listens on the first node's network";
    EXPECT_NE(ns, node_namespace(b_)) << "server " << pid << " listens on the second node's network";
  }
  EXPECT_NE(rank_of_server.begin()->second, std::next(rank_of_server.begin())->second);
}

}  // namespace
