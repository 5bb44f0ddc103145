// Episodes against helios-base's goalkeeper and defenders (issue 42). The live tests need
// RCSSSERVER and HELIOS (tools/build-rcssserver, tools/build-helios); the others need neither.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <thread>

#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "evaluation/fitness.hpp"
#include "experiment/experiment.hpp"
#include "robocup/evaluator.hpp"
#include "run/play.hpp"
#include "support/error_of.hpp"
#include "support/live_server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using robocup::EpisodeEnd;
using test_support::error_of;

const std::string kKeeperDefender = "trainer/configs/opponents/keeper-defender.yaml";

experiment::Experiment parse(const std::string& opposition_section) {
  return experiment::parse_experiment("environment: robocup\nopposition:\n" + opposition_section,
                                      test_support::source_path("trainer/configs/x.yaml"));
}

TEST(Opponents, StartsAreReproducibleAndInTheirRegion) {
  const evaluation::StartRegion region{0, 25, -20, 20, evaluation::StartRegion::Ball::AtFeet};
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const evaluation::Placement p = evaluation::start_placement(seed, region, 3);
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 25);
    EXPECT_LE(std::abs(p.y), 20);
    EXPECT_DOUBLE_EQ(p.ball_x, p.x + 0.6);  // kickable at once
    EXPECT_DOUBLE_EQ(p.ball_y, p.y);
    ASSERT_EQ(p.opponents.size(), 3u);
    EXPECT_GE(p.opponents[0].first, 50.5);  // the goalkeeper on its line's middle
    EXPECT_LE(std::abs(p.opponents[0].second), 4);
    for (std::size_t k = 1; k < 3; ++k) {  // defenders between the ball and their goal
      EXPECT_GE(p.opponents[k].first, p.ball_x);
      EXPECT_LE(p.opponents[k].first, 47);
      EXPECT_LE(std::abs(p.opponents[k].second), 15);
    }
    EXPECT_EQ(p.opponents[1].first, evaluation::start_placement(seed, region, 3).opponents[1].first);
  }
  // Table 8's start is as it was: the same player spots, the ball on the centre spot.
  const evaluation::Placement table8 = evaluation::start_placement(7);
  EXPECT_EQ(table8.x, evaluation::start_placement(7, {}, 2).x);
  EXPECT_EQ(table8.ball_x, 0);
  EXPECT_TRUE(table8.opponents.empty());
}

TEST(Opponents, TheExperimentNamesThemAndWritesThemBack) {
  const experiment::Experiment e = experiment::load_experiment(test_support::source_path(kKeeperDefender));
  EXPECT_EQ(e.setup.opposition.count(), 2);
  EXPECT_EQ(e.setup.opposition.hold_cycles, 5);
  EXPECT_TRUE(e.setup.opposition.helios.empty());  // env: $HELIOS
  EXPECT_TRUE(e.setup.opposition.half_field);
  EXPECT_EQ(e.setup.opposition.start.ball, evaluation::StartRegion::Ball::AtFeet);
  EXPECT_EQ(e.setup.opposition.start.x_max, 30);
  EXPECT_EQ(e.setup.fitness, evaluation::FitnessFunction::Opposition);
  const experiment::Experiment keeper =
      experiment::load_experiment(test_support::source_path("trainer/configs/opponents/keeper.yaml"));
  EXPECT_EQ(keeper.setup.opposition.count(), 1);
  const std::string text = experiment::to_yaml(e, "default", "default", "default");
  const experiment::Experiment back =
      experiment::parse_experiment(text, test_support::source_path(kKeeperDefender));
  EXPECT_EQ(experiment::to_yaml(back, "default", "default", "default"), text);
  EXPECT_EQ(back.setup.opposition.count(), 2);
  EXPECT_EQ(parse("  defenders: none\n").setup.opposition.count(), 0);
  EXPECT_EQ(experiment::load_experiment(test_support::source_path("trainer/configs/chapter5/table7.yaml"))
                .setup.opposition.count(),
            0);
}

TEST(Opponents, BadSettingsAreLocatedErrors) {
  const auto error = [](const std::string& section) { return error_of([&] { parse(section); }); };
  EXPECT_NE(error("  start:\n    region: [0, 25, -20]\n").find("x.yaml:4"), std::string::npos);
  EXPECT_NE(error("  start:\n    region: [0, 25, -20]\n").find("[x min, x max, y min, y max]"),
            std::string::npos);
  EXPECT_NE(error("  start:\n    region: [25, 0, -20, 20]\n").find("a minimum is above its maximum"),
            std::string::npos);
  EXPECT_NE(error("  start:\n    region: [0, 60, -20, 20]\n").find("x.yaml:4"), std::string::npos);
  EXPECT_NE(error("  start:\n    ball: head\n").find("centre, at_feet"), std::string::npos);
  EXPECT_NE(error("  half_field: true\n").find("the start region must lie in theirs"), std::string::npos);
  EXPECT_NE(error("  defenders: some\n").find("x.yaml:3"), std::string::npos);
  EXPECT_NE(error("  defenders: 11\n").find("x.yaml:3"), std::string::npos);
  EXPECT_NE(error("  keeper: 1\n").find("keeper"), std::string::npos);
  EXPECT_NE(error("  simplesoccer:\n    catch_probability: 2\n").find("x.yaml:4"), std::string::npos);
  EXPECT_NE(error("  simplesoccer:\n    keeper_speed: 2\n").find("keeper_speed"), std::string::npos);
}

// Goals first, then how near the ball came; a shot on target and keeping the ball are worth a
// tenth each.
TEST(Opponents, TheOppositionFitnessRanksGoalsNearnessShotsAndLosses) {
  using evaluation::FitnessFunction;
  const auto f = [](int goals, int kicks, double closest, int shots, bool lost) {
    evaluation::GameOutcome g{goals, kicks, 100, closest, 40, shots, lost};
    return evaluation::fitness(FitnessFunction::Opposition, g, 1);
  };
  EXPECT_DOUBLE_EQ(f(1, 3, 0, 1, false), 0.5);
  EXPECT_DOUBLE_EQ(f(0, 0, 40, 0, true), 1.0);  // never kicked
  EXPECT_DOUBLE_EQ(f(0, 2, 40, 0, true), 1.0);  // kicked, no nearer, no shot, lost
  EXPECT_DOUBLE_EQ(f(0, 2, 20, 0, true), 0.85);
  EXPECT_DOUBLE_EQ(f(0, 2, 20, 1, true), 0.75);
  EXPECT_DOUBLE_EQ(f(0, 2, 20, 1, false), 0.65);
  EXPECT_DOUBLE_EQ(f(0, 2, 80, 0, false), 0.9);  // kicked away: no worse than not nearer
  EXPECT_GT(f(0, 2, 1, 3, false), f(1, 3, 0, 1, false));
}

TEST(Opponents, AMissingOrBrokenHeliosFolderIsAClearError) {
  const test_support::ScratchDir dir("helios-folder");
  const std::string none = error_of([&] { robocup::helios_folder((dir.path() / "nowhere").string()); });
  EXPECT_NE(none.find("is not a folder"), std::string::npos) << none;
  const std::string empty = error_of([&] { robocup::helios_folder(dir.path().string()); });
  EXPECT_NE(empty.find("has no player.conf"), std::string::npos) << empty;
  EXPECT_NE(empty.find("tools/build-helios"), std::string::npos) << empty;
  std::ofstream(dir.path() / "player.conf") << "";
  fs::create_directory(dir.path() / "formations-dt");
  std::ofstream(dir.path() / "sample_player") << "#!/bin/sh\n";
  const std::string not_executable = error_of([&] { robocup::helios_folder(dir.path().string()); });
  EXPECT_NE(not_executable.find("no executable sample_player"), std::string::npos) << not_executable;
  ::chmod((dir.path() / "sample_player").c_str(), 0755);
  EXPECT_EQ(robocup::helios_folder(dir.path().string()), fs::absolute(dir.path()).string());
  const char* old = std::getenv("HELIOS");
  const std::string kept = old ? old : "";
  ::unsetenv("HELIOS");
  const std::string unset = error_of([] { robocup::helios_folder(""); });
  if (!kept.empty()) ::setenv("HELIOS", kept.c_str(), 1);
  EXPECT_NE(unset.find("set HELIOS or opposition.helios"), std::string::npos) << unset;
}

robocup::RoboCupSetup opposed_setup(const std::string& binary, const std::string& helios) {
  experiment::Experiment e = experiment::load_experiment(test_support::source_path(kKeeperDefender));
  e.robocup.server = binary;
  e.setup.opposition.helios = helios;
  robocup::RoboCupSetup s = experiment::robocup_setup(e, 1);
  s.pitch.server.options = test_support::training_options();
  s.games = 1;
  return s;
}

brain::RuleSet champion() {
  return brain::load_rules(test_support::source_path("rulesets/table5-champion.rules"));
}

// The Table 5 champion against a goalkeeper and a defender: every episode ends in one of the
// ways an attack ends, the keeper catches some, and nothing of the pitch outlives it.
TEST(Live, EpisodesAgainstHeliosBaseEndAsAnAttackEnds) {
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  std::atomic<bool> stop{false};
  std::map<EpisodeEnd, int> ends;
  std::vector<pid_t> pids;
  {
    robocup::RoboCupEvaluator ev(opposed_setup(binary, helios), stop);
    const brain::Engine engine(champion(), ev.setup().player.membership, ev.setup().player.engine);
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      const robocup::EpisodeLog l = ev.play_episode(engine, seed, 0);
      ++ends[l.result.end];
      EXPECT_LE(l.result.cycles, 300);
      EXPECT_LE(l.result.closest_to_goal, l.result.start_to_goal);
      EXPECT_GE(l.result.start_x, 0);
      EXPECT_LE(l.result.goals, 1);
      EXPECT_GE(l.fitness, l.result.goals > 0 ? 0.5 : 0.5 + 1e-9);
    }
    pids = ev.opponent_pids();
    pids.push_back(ev.server_pids().at(0));
    EXPECT_EQ(ev.restarts(), 0);
  }
  ASSERT_EQ(pids.size(), 3u);
  for (const pid_t p : pids) EXPECT_TRUE(test_support::gone_within(p, 2s)) << p;
  EXPECT_GT(ends[EpisodeEnd::Caught], 0) << "the goalkeeper catches";
  EXPECT_GT(ends[EpisodeEnd::Caught] + ends[EpisodeEnd::Lost] + ends[EpisodeEnd::OutOfHalf], 15);
  EXPECT_EQ(ends[EpisodeEnd::Idle], 0);
}

// helios-base's own attacker in our player's place: the same starts, its kicks counted from the
// trainer's view, and it scores against the goalkeeper alone sometimes.
TEST(Live, HeliosBasesAttackerPlaysTheSameStarts) {
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  std::atomic<bool> stop{false};
  robocup::RoboCupSetup ours = opposed_setup(binary, helios);
  robocup::RoboCupSetup anchor = ours;
  anchor.pitch.helios_attacker = true;
  robocup::RoboCupEvaluator ev(anchor, stop), mine(ours, stop);
  const brain::Engine engine(champion(), ours.player.membership, ours.player.engine);
  int kicks = 0, ended_by_play = 0;
  std::vector<pid_t> pids;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const robocup::EpisodeLog l = ev.play_episode(engine, seed, 0);
    EXPECT_EQ(l.result.start_x, mine.play_episode(engine, seed, 0).result.start_x);
    kicks += l.result.kicks;
    ended_by_play += l.result.end != EpisodeEnd::Idle && l.result.end != EpisodeEnd::TimeUp;
  }
  EXPECT_GT(kicks, 12) << "it dribbles: more than one kick an episode";
  EXPECT_EQ(ended_by_play, 12);
  EXPECT_EQ(ev.restarts(), 0);
}

TEST(Opponents, HeliosBasesAttackerIsForRcssserverAndTakesNoRuleSet) {
  run::PlayOptions o;
  o.helios_attacker = true;
  EXPECT_NE(error_of([&] { run::play(o, false); }).find("--helios-attacker plays on rcssserver"),
            std::string::npos);
  o.helios_attacker = false;
  EXPECT_NE(error_of([&] { run::play(o, false); }).find("play needs --ruleset"), std::string::npos);
}

// kill -9 to a trainer playing against opponents: its helios-base players go with its servers.
TEST(Live, NoOpponentOutlivesAKilledTrainer) {
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  const test_support::ScratchDir dir("opponents-kill");
  const std::string marker = "FS_TEST_MARK=opponents-" + std::to_string(::getpid());
  std::vector<std::string> env = rcss::environment_with("RCSSSERVER", binary);
  env.push_back(marker);
  rcss::ChildProcess play(
      {FS_TRAINER_BINARY, "play", "--config", test_support::source_path(kKeeperDefender), "--ruleset",
       test_support::source_path("rulesets/table5-champion.rules"), "--games", "5000", "--threads", "1"},
      env, dir.path(), "play.log");
  const auto helios_players = [&] {
    int n = 0;
    for (const pid_t p : test_support::marked_processes(marker))
      n += test_support::proc_text(test_support::proc_dir(p) / "comm") == "sample_player\n";
    return n;
  };
  for (int i = 0; i < 500 && helios_players() < 2; ++i) std::this_thread::sleep_for(20ms);
  ASSERT_EQ(helios_players(), 2) << play.log();
  ::kill(play.pid(), SIGKILL);
  play.stop();  // reaps the trainer and ends this test's own watcher of it, which carries the marker too
  for (int i = 0; i < 100 && !test_support::marked_processes(marker).empty(); ++i)
    std::this_thread::sleep_for(20ms);
  for (const pid_t p : test_support::marked_processes(marker)) {
    std::string cmd = test_support::proc_text(test_support::proc_dir(p) / "cmdline");
    for (char& c : cmd) c = c ? c : ' ';
    ADD_FAILURE() << "outlived the trainer: " << p << " " << cmd.substr(0, 200);
  }
}

// An opponent killed mid-run: its pitch is replaced and the episode played again.
TEST(Live, AnOpponentThatDiesIsReplacedWithItsPitch) {
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  std::atomic<bool> stop{false};
  robocup::RoboCupEvaluator ev(opposed_setup(binary, helios), stop);
  const brain::Engine engine(champion(), ev.setup().player.membership, ev.setup().player.engine);
  ev.play_episode(engine, 1, 0);
  const std::vector<pid_t> before = ev.opponent_pids();
  ASSERT_EQ(before.size(), 2u);
  ::kill(before[0], SIGKILL);  // the goalkeeper
  ASSERT_TRUE(test_support::gone_within(before[0], 2s));
  const robocup::EpisodeLog l = ev.play_episode(engine, 2, 0);
  EXPECT_EQ(ev.restarts(), 1);
  EXPECT_GT(l.result.cycles, 0);
  const std::vector<pid_t> after = ev.opponent_pids();
  ASSERT_EQ(after.size(), 2u);
  EXPECT_NE(after[0], before[0]);
  EXPECT_TRUE(test_support::gone_within(before[1], 2s)) << "the old defender went with its pitch";
}

// A helios-base folder whose player dies at once, or never joins: the run stops with an error
// that names the opponent and shows its output, and leaves nothing running.
void broken_opponent(const std::string& script, const std::string& expected) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir dir("broken-helios");
  std::ofstream(dir.path() / "player.conf") << "";
  fs::create_directory(dir.path() / "formations-dt");
  std::ofstream(dir.path() / "sample_player")
      << "#!/bin/sh\necho \"$$\" > " << (dir.path() / "pid").string() << "\n"
      << script << "\n";
  ::chmod((dir.path() / "sample_player").c_str(), 0755);
  std::atomic<bool> stop{false};
  robocup::RoboCupSetup setup = opposed_setup(binary, dir.path().string());
  setup.pitch.startup = 1500ms;
  setup.attempts = 1;
  robocup::RoboCupEvaluator ev(setup, stop);
  const brain::Engine engine(champion(), setup.player.membership, setup.player.engine);
  const std::string e = error_of([&] { ev.play_episode(engine, 1, 0); });
  EXPECT_NE(e.find("helios-base's goalkeeper"), std::string::npos) << e;
  EXPECT_NE(e.find(expected), std::string::npos) << e;
  std::ifstream pid_file(dir.path() / "pid");
  pid_t pid = 0;
  ASSERT_TRUE(pid_file >> pid);
  EXPECT_TRUE(test_support::gone_within(pid, 2s));
}

TEST(Live, AnOpponentThatCrashesAtOnceIsNamed) {
  broken_opponent("echo 'cannot load librcsc' >&2; exit 127",
                  "ended before it joined; its output ends:\ncannot load librcsc");
}
TEST(Live, AnOpponentThatNeverJoinsIsNamed) {
  broken_opponent("exec sleep 60", "did not join within 1500 ms");
}

}  // namespace
