// Evaluation on rcssserver. The live tests run only when RCSSSERVER names an executable
// rcssserver (17 or newer) and skip otherwise; the others need no server.
#include <gtest/gtest.h>
#include <signal.h>

#include <spdlog/spdlog.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "brain/config_reader.hpp"
#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "experiment/experiment.hpp"
#include "ga/chromosome.hpp"
#include "landscape/statistics.hpp"
#include "robocup/evaluator.hpp"
#include "support/live_server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test_support::training_options;

robocup::RoboCupSetup live_setup(const std::string& binary, int servers) {
  robocup::RoboCupSetup s;
  s.player.membership = brain::default_membership(brain::Environment::RoboCup);
  s.player.default_action = skills::DefaultAction::Hunt1;
  s.pitch.server = {binary, training_options()};
  s.servers = servers;
  return s;
}

brain::RuleSet rules(const std::string& text) {
  return brain::parse_rules(text, "test rules", brain::SkillSet::chapter4());
}

TEST(Options, MalformedLineIsNamed) {
  EXPECT_EQ(rcss::parse_options("# c\n\nserver::a=1\n  server::b=x  \n", "f").size(), 2u);
  try {
    rcss::parse_options("server::a=1\nsynch_mode true\n", "training.options");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("training.options:2"), std::string::npos) << e.what();
  }
}

TEST(Placement, OwnHalfAndReproducible) {
  for (std::uint64_t s = 0; s < 500; ++s) {
    const robocup::Placement p = robocup::start_placement(s);
    EXPECT_LT(p.x, 0);
    EXPECT_GT(p.x, -52.5);
    EXPECT_LT(std::abs(p.y), 34);
    EXPECT_EQ(p.x, robocup::start_placement(s).x);
  }
  EXPECT_NE(robocup::start_placement(1).x, robocup::start_placement(2).x);
}

TEST(Spearman, RanksWithTies) {
  EXPECT_DOUBLE_EQ(landscape::spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(landscape::spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_DOUBLE_EQ(landscape::spearman({1, 1, 1}, {1, 2, 3}), 0.0);  // a constant column
  // Ties share their mean rank: ranks (1.5, 1.5, 3) against (1, 2, 3).
  EXPECT_NEAR(landscape::spearman({5, 5, 9}, {1, 2, 3}), 0.8660254, 1e-6);
}

// The chapter 5 configs: RoboCup membership (metres), Eq 6, the thesis's Random Turn, Tables 7-9.
TEST(Experiment, Chapter5Configs) {
  const experiment::Experiment t7 =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter5/table7.yaml"));
  EXPECT_EQ(t7.environment, brain::Environment::RoboCup);
  EXPECT_EQ(t7.setup.fitness, evaluation::FitnessFunction::RoboCup);
  EXPECT_EQ(t7.ga.generations, 5);
  EXPECT_EQ(t7.ga.population, 200);
  EXPECT_EQ(t7.trials, 10);
  EXPECT_EQ(t7.setup.player.default_action, skills::DefaultAction::Hunt3);
  EXPECT_NE(t7.membership_text.find("metres"), std::string::npos);
  EXPECT_EQ(t7.robocup.rules.max_cycles, 1200);
  EXPECT_EQ(t7.robocup.rules.idle_cycles, 100);
  EXPECT_EQ(t7.robocup.rules.target_goals, 10);
  const int copies[] = {1, 3, 5, 10};
  for (int k = 1; k <= 4; ++k) {
    const auto e = experiment::load_experiment(
        test_support::source_path("trainer/configs/chapter5/table9-exp" + std::to_string(k) + ".yaml"));
    EXPECT_EQ(e.seed_copies, copies[k - 1]);
    EXPECT_EQ(e.environment, brain::Environment::RoboCup);
  }
  EXPECT_EQ(experiment::load_experiment(test_support::source_path("trainer/configs/chapter5/unseeded.yaml"))
                .ga.generations,
            25);
  // The resolved experiment written into a run folder reads back the same.
  const fs::path dir = fs::temp_directory_path() / ("fs-robocup-yaml-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "membership.yaml") << t7.membership_text;
  std::ofstream(dir / "simplesoccer.yaml") << t7.simulator_text;
  std::ofstream(dir / "server.options") << t7.robocup.options_text;
  std::ofstream(dir / "config.yaml") << experiment::to_yaml(t7, "membership.yaml", "simplesoccer.yaml",
                                                            "server.options");
  const experiment::Experiment back = experiment::load_experiment((dir / "config.yaml").string());
  EXPECT_EQ(back.environment, brain::Environment::RoboCup);
  EXPECT_EQ(back.robocup.options_text, t7.robocup.options_text);
  EXPECT_EQ(back.robocup.rules.max_cycles, 1200);
  EXPECT_EQ(back.setup.fitness, evaluation::FitnessFunction::RoboCup);
  fs::remove_all(dir);
}

TEST(Experiment, RoboCupRejectsTheSimpleSoccerFitness) {
  const fs::path dir = fs::temp_directory_path() / ("fs-robocup-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "environment: robocup\nfitness:\n  function: simplesoccer\n";
  std::ofstream(dir / "opts.yaml") << "robocup:\n  options: nope.options\n";
  EXPECT_THROW(experiment::load_experiment((dir / "bad.yaml").string()), brain::ConfigError);
  try {
    experiment::load_experiment((dir / "opts.yaml").string());
    ADD_FAILURE();
  } catch (const brain::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.options"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Options without the referee would let every game score 0 and the run "succeed": refused,
// naming the file, in an experiment and in `trainer play --server-options`.
TEST(Experiment, ServerOptionsWithoutTheRefereeAreRefused) {
  test_support::ScratchDir dir("fs-robocup-referee");
  std::ofstream(dir.path() / "quiet.options") << "server::synch_mode=true\nserver::coach=true\n";
  std::ofstream(dir.path() / "quiet.yaml") << "environment: robocup\nrobocup:\n  options: quiet.options\n";
  try {
    experiment::load_experiment((dir.path() / "quiet.yaml").string());
    ADD_FAILURE();
  } catch (const brain::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("quiet.options: needs server::coach_w_referee=true"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("quiet.yaml:3"), std::string::npos) << e.what();
  }
  rcss::ChildProcess play({FS_TRAINER_BINARY, "play", "--env", "robocup", "--ruleset",
                           test_support::source_path("rulesets/table5-champion.rules"), "--server-options",
                           (dir.path() / "quiet.options").string()},
                          rcss::environment_with("RCSSSERVER", "/bin/true"), dir.path(), "play.log");
  EXPECT_EQ(play.wait(30s), std::optional<int>(1)) << play.log();
  EXPECT_NE(play.log().find("quiet.options: needs server::coach_w_referee=true"), std::string::npos)
      << play.log();
}

TEST(Server, MissingBinaryExplainsWhatToDo) {
  try {
    rcss::server_binary(test_support::source_path("server-configs/no-such-rcssserver"));
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an executable"), std::string::npos) << e.what();
  }
}

ga::Chromosome chromosome(const std::string& text) { return ga::encode(rules(text)); }

std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A rule set that never scores: with Random Turn as its default the player keeps acting, so
// every episode runs its full 1200 cycles.
const char* kTurner = "if Goal is VeryNear then Turn Left\n";

robocup::RoboCupSetup turner_setup(const std::string& binary) {
  robocup::RoboCupSetup s = live_setup(binary, 1);
  s.player.default_action = skills::DefaultAction::Hunt3;
  return s;
}

// The Table 5 SimpleSoccer champion fetches the ball (Goto Ball) and dribbles it into the goal
// on rcssserver too: an evaluation end to end with goals counted from the referee.
TEST(Live, EvaluationScoresGoals) {
  FS_REQUIRE_LIVE_SERVER(binary);
  std::atomic<bool> stop{false};
  robocup::RoboCupSetup setup = live_setup(binary, 1);
  setup.games = 3;
  robocup::RoboCupEvaluator ev(setup, stop);
  const brain::RuleSet champion =
      brain::load_rules(test_support::source_path("rulesets/table5-champion.rules"));
  std::vector<robocup::EpisodeLog> log;
  const ga::Evaluation e = ev.evaluate_rules(champion, 7, 0, &log);
  ASSERT_EQ(log.size(), 3u);
  int goals = 0;
  for (const robocup::EpisodeLog& l : log) {
    goals += l.result.goals;
    EXPECT_LE(l.result.cycles, 1200);
    EXPECT_GE(l.result.kicks, l.result.goals);  // every goal needs a kick
    if (l.result.end == robocup::EpisodeEnd::TargetGoals) {
      EXPECT_EQ(l.result.goals, 10);
    }
    if (l.result.goals > 0) {
      EXPECT_DOUBLE_EQ(l.fitness, 0.5 / l.result.goals);
    }
  }
  EXPECT_GT(goals, 0);
  EXPECT_TRUE(e.valid);
  EXPECT_LE(e.fitness, 0.5);
  EXPECT_DOUBLE_EQ(e.goals, goals / 3.0);
  EXPECT_EQ(ev.restarts(), 0);
}

// A server killed, or one that stops answering (SIGSTOP), mid-batch: the watchdog notices
// within its 1.5 s, a new server takes over, the episode is played again and every candidate
// of the batch gets a whole 1200-cycle evaluation.
void kill_mid_batch(int signal) {
  FS_REQUIRE_LIVE_SERVER(binary);
  std::atomic<bool> stop{false};
  robocup::RoboCupEvaluator ev(turner_setup(binary), stop);
  const ga::Chromosome c = chromosome(kTurner);
  std::vector<ga::Candidate> batch;
  for (std::uint64_t i = 0; i < 4; ++i) batch.push_back({&c, i});
  std::vector<ga::Evaluation> out(batch.size());
  pid_t victim = -1;
  std::thread killer([&] {
    for (int i = 0; i < 2000 && ev.cycles() < 1500; ++i) std::this_thread::sleep_for(5ms);
    const auto pids = ev.server_pids();
    if (pids.empty()) return;
    victim = pids.front();
    ::kill(victim, signal);
  });
  const auto t0 = std::chrono::steady_clock::now();
  ev.evaluate(batch, out);
  killer.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_GT(victim, 0);
  if (signal == SIGSTOP) ::kill(victim, SIGKILL);  // stopped processes ignore SIGTERM; ours anyway
  EXPECT_EQ(ev.restarts(), 1);
  for (const ga::Evaluation& e : out) {
    EXPECT_TRUE(e.valid);
    EXPECT_EQ(e.ticks, 1200);
    EXPECT_EQ(e.fitness, 1.0);
  }
  const auto pids = ev.server_pids();
  ASSERT_EQ(pids.size(), 1u);
  EXPECT_NE(pids.front(), victim);
  // a bound, not a benchmark: a batch waiting on the dead server would never end, and on a
  // machine loaded with three match series four episodes and a restart took 16 s
  EXPECT_LT(seconds, 60.0) << "four episodes and one restart";
  std::printf("[   live   ] batch of 4 with one restart: %.2f s\n", seconds);
}

TEST(Live, KilledServerIsReplaced) { kill_mid_batch(SIGKILL); }
TEST(Live, FrozenServerIsReplaced) { kill_mid_batch(SIGSTOP); }

// `trainer evolve --env robocup`: stopped after one generation and resumed, the run ends with
// both generations and one episode row per individual and generation; SIGINT during a run stops
// it with status 130, its servers gone.
TEST(Live, EvolveResumesAndStopsOnInterrupt) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const fs::path dir = fs::temp_directory_path() / ("fs-robocup-evolve-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream y(dir / "small.yaml");
    y << "base: " << test_support::source_path("trainer/configs/chapter5/compare-random.yaml") << "\n"
      << "trials: 1\nga:\n  population: 6\n  generations: 2\nrobocup:\n  servers: 2\n  max_cycles: 300\n";
  }
  const auto env = rcss::environment_with("RCSSSERVER", binary);
  const std::string trainer = FS_TRAINER_BINARY;
  const std::string run = (dir / "run").string();
  {
    rcss::ChildProcess first(
        {trainer, "evolve", "--config", (dir / "small.yaml").string(), "--out", run, "--stop-after", "1"},
        env, dir, "first.log");
    ASSERT_EQ(first.wait(60s), std::optional<int>(0)) << first.log();
  }
  EXPECT_EQ(file_text(fs::path(run) / "trial-01" / "episodes.csv").find("\n1,"), std::string::npos);
  {  // a damaged episode log stops the resume before any play, naming the line
    const fs::path damaged = dir / "damaged";
    fs::copy(run, damaged, fs::copy_options::recursive);
    fs::remove(damaged / ".lock");
    std::ofstream(damaged / "trial-01" / "episodes.csv", std::ios::app) << "garbage\n";
    rcss::ChildProcess resumed({trainer, "evolve", "--resume", damaged.string()}, env, dir, "damaged.log");
    EXPECT_EQ(resumed.wait(60s), std::optional<int>(1)) << resumed.log();
    EXPECT_NE(resumed.log().find("episodes.csv:8: 1 cells, the header has 12"), std::string::npos)
        << resumed.log();
  }
  {
    rcss::ChildProcess resumed({trainer, "evolve", "--resume", run}, env, dir, "resumed.log");
    ASSERT_EQ(resumed.wait(60s), std::optional<int>(0)) << resumed.log();
  }
  const std::string episodes = file_text(fs::path(run) / "trial-01" / "episodes.csv");
  int rows[2] = {0, 0};
  std::istringstream in(episodes);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) ++rows[line[0] - '0'];
  EXPECT_EQ(rows[0], 6);
  EXPECT_EQ(rows[1], 6);
  EXPECT_TRUE(fs::exists(fs::path(run) / "best.rules"));
  EXPECT_NE(file_text(fs::path(run) / "rcssserver.txt").find("version: rcssserver"), std::string::npos);

  // Interrupted: a long run, SIGINT once its servers play.
  rcss::ChildProcess long_run({trainer, "evolve", "--config", (dir / "small.yaml").string(), "--out",
                               (dir / "long").string(), "--generations", "1000"},
                              env, dir, "long.log");
  std::vector<pid_t> servers;
  for (int i = 0; i < 500 && servers.size() < 2; ++i) {
    std::this_thread::sleep_for(20ms);
    servers.clear();
    for (const auto& p : fs::directory_iterator(test_support::kProc)) {
      std::ifstream stat(p.path() / "stat");
      std::string pid, comm, state;
      pid_t ppid = 0;
      if (stat >> pid >> comm >> state >> ppid && ppid == long_run.pid() && comm == "(rcssserver)")
        servers.push_back(std::stoi(pid));
    }
  }
  ASSERT_EQ(servers.size(), 2u) << long_run.log();
  std::this_thread::sleep_for(500ms);
  ::kill(long_run.pid(), SIGINT);
  EXPECT_EQ(long_run.wait(5s), std::optional<int>(130)) << long_run.log();
  for (pid_t s : servers) EXPECT_TRUE(test_support::gone(s)) << "server " << s << " left running";
  fs::remove_all(dir);
}

using test_support::gone;

// The servers of a running `trainer play`, pid and port, from its notes "trainer: info: rcssserver
// (pid N) on port P" (waits until `count` are there, or about 10 s).
std::vector<std::pair<pid_t, int>> servers_of(const rcss::ChildProcess& play, std::size_t count) {
  std::vector<std::pair<pid_t, int>> servers;
  for (int i = 0; i < 500 && servers.size() < count; ++i) {
    std::this_thread::sleep_for(20ms);
    servers.clear();
    std::istringstream log(play.log());
    for (std::string line; std::getline(log, line);)
      if (const std::size_t at = line.find("rcssserver (pid "); at != std::string::npos)
        servers.emplace_back(std::stoi(line.substr(at + 16)), std::stoi(line.substr(line.rfind(' ') + 1)));
  }
  return servers;
}

// `trainer play --env robocup` stopped by `signal` in the middle of its games: within 2 s no
// rcssserver of it and no scratch folder is left. With kill -9 nothing of the trainer runs to
// clean up; SIGINT stops it with status 130, as the README promises.
void stop_play(int signal) {
  FS_REQUIRE_LIVE_SERVER(binary);
  test_support::ScratchDir dir("fs-robocup-stop");
  const auto env = rcss::environment_with("RCSSSERVER", binary);
  rcss::ChildProcess play(
      {FS_TRAINER_BINARY, "play", "--env", "robocup", "--ruleset",
       test_support::source_path("rulesets/table5-champion.rules"), "--games", "1000", "--threads", "2"},
      env, dir.path(), "play.log");
  std::vector<pid_t> servers;
  for (const auto& [pid, port] : servers_of(play, 2)) servers.push_back(pid);
  ASSERT_EQ(servers.size(), 2u) << play.log();
  std::vector<fs::path> scratch;
  for (pid_t s : servers) scratch.push_back(fs::read_symlink(test_support::proc_dir(s) / "cwd"));
  for (const fs::path& d : scratch) ASSERT_EQ(d.filename().string().rfind("fs-rcss-", 0), 0u) << d;
  std::this_thread::sleep_for(300ms);
  ::kill(play.pid(), signal);
  const auto stopped = std::chrono::steady_clock::now();
  if (signal == SIGINT) {
    EXPECT_EQ(play.wait(5s), std::optional<int>(130)) << play.log();
  }
  auto all_clean = [&] {
    for (pid_t s : servers)
      if (!gone(s)) return false;
    for (const fs::path& d : scratch)
      if (fs::exists(d)) return false;
    return true;
  };
  while (!all_clean() && std::chrono::steady_clock::now() - stopped < 2s) std::this_thread::sleep_for(20ms);
  for (pid_t s : servers) EXPECT_TRUE(gone(s)) << "server " << s << " outlived the trainer";
  for (const fs::path& d : scratch) EXPECT_FALSE(fs::exists(d)) << d << " outlived the trainer";
  std::printf("[   live   ] after signal %d to the trainer, clean in %.2f s\n", signal,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count());
}

TEST(Live, NothingOutlivesAKilledTrainer) { stop_play(SIGKILL); }
TEST(Live, PlayStopsOnInterruptWithStatus130) { stop_play(SIGINT); }

// The local UDP ports of this process's network namespace.
// The inodes of the UDP sockets in this process's network namespace (the tenth column of
// /proc/net/udp): a socket is there exactly when it lives in that namespace, whatever its port
// (a port number alone can be another process's on a busy machine).
std::vector<std::string> udp_socket_inodes() {
  std::vector<std::string> inodes;
  std::ifstream in(test_support::proc_dir() / "net" / "udp");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string field;
    for (int k = 0; k < 10 && row >> field; ++k) {
    }
    inodes.push_back(field);
  }
  return inodes;
}

// The inodes of process `pid`'s sockets, from its descriptors ("socket:[N]").
std::vector<std::string> socket_inodes_of(pid_t pid) {
  std::vector<std::string> inodes;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator(test_support::proc_dir(pid) / "fd", ec)) {
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.push_back(target.substr(8, target.size() - 9));
  }
  return inodes;
}

std::string net_namespace(pid_t pid) {
  return fs::read_symlink(test_support::proc_dir(pid) / "ns" / "net").string();
}

// Training servers listen on every interface; isolated, they have no socket in the namespace
// the trainer was started in, so nothing outside the trainer can join a pitch. With isolation
// off, the same check sees the server's ports (so the check can fail).
TEST(Live, IsolatedServersHaveNoSocketOutsideTheTrainer) {
  FS_REQUIRE_LIVE_SERVER(binary);
  test_support::ScratchDir dir("fs-robocup-isolation");
  const auto env = rcss::environment_with("RCSSSERVER", binary);
  for (const char* mode : {"required", "off"}) {
    rcss::ChildProcess play({FS_TRAINER_BINARY, "play", "--env", "robocup", "--ruleset",
                             test_support::source_path("rulesets/table5-champion.rules"), "--games", "1000",
                             "--threads", "1", "--isolation", mode},
                            env, dir.path(), std::string("play-") + mode + ".log");
    const auto found = servers_of(play, 1);
    const auto [server, port] = found.empty() ? std::pair<pid_t, int>{-1, -1} : found.front();
    if (server < 0 && play.log().find("required but unavailable") != std::string::npos &&
        !test_support::under_ci())
      GTEST_SKIP() << "this kernel refuses network namespaces: " << play.log();
    ASSERT_GT(server, 0) << play.log();
    const std::vector<std::string> here = udp_socket_inodes(), its = socket_inodes_of(server);
    ASSERT_FALSE(its.empty()) << "the server " << server << " on port " << port << " has no socket";
    const bool visible = std::any_of(its.begin(), its.end(), [&](const std::string& i) {
      return std::find(here.begin(), here.end(), i) != here.end();
    });
    if (std::string(mode) == "required") {
      EXPECT_NE(net_namespace(server), net_namespace(-1));
      EXPECT_FALSE(visible) << "port " << port << " is open in the trainer's original namespace";
    } else {
      EXPECT_EQ(net_namespace(server), net_namespace(-1));
      EXPECT_TRUE(visible) << "port " << port;
    }
    ::kill(play.pid(), SIGINT);
    EXPECT_EQ(play.wait(5s), std::optional<int>(130)) << play.log();
  }
}

// RCSSSERVER may be a wrapper script that runs the server as its child: when the evaluator is
// done, neither the wrapper nor the server it started is left.
TEST(Live, AWrappedServerLeavesNoChildren) {
  FS_REQUIRE_LIVE_SERVER(binary);
  test_support::ScratchDir dir("fs-robocup-wrapper");
  const fs::path wrapper = dir.path() / "rcssserver-wrapper";
  std::ofstream(wrapper) << "#!/bin/sh\n\"" << binary << "\" \"$@\"\necho wrapper done\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  const std::string marker = "FS_TEST_MARK=wrapper-" + std::to_string(::getpid());
  ::putenv(const_cast<char*>(marker.c_str()));
  {
    std::atomic<bool> stop{false};
    robocup::RoboCupSetup setup = live_setup(wrapper.string(), 2);
    robocup::RoboCupEvaluator ev(setup, stop);
    const ga::Chromosome c = chromosome(kTurner);
    std::vector<ga::Candidate> batch{{&c, 1}, {&c, 2}};
    std::vector<ga::Evaluation> out(batch.size());
    ev.evaluate(batch, out);
    EXPECT_GE(test_support::marked_processes(marker).size(), 4u)
        << "two wrappers and their two servers (and watchers) while they run";
  }
  // SIGKILL is delivered asynchronously: give the kernel a moment to finish them.
  for (int i = 0; i < 50 && !test_support::marked_processes(marker).empty(); ++i)
    std::this_thread::sleep_for(20ms);
  EXPECT_TRUE(test_support::marked_processes(marker).empty());
  ::unsetenv("FS_TEST_MARK");
}

}  // namespace
