// The command-line convention every binary keeps (README "Exit codes"): --version names the
// version and commit, usage errors exit 2 naming the option, bad input files exit 1 naming the
// place, logs are "PROGRAM: LEVEL: message" lines, and data paths resolve to installed data.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rcss/server.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Ran {
  int status;
  std::string log;
};

Ran run(std::vector<std::string> args, const fs::path& dir, const std::string& env_name = "FS_UNUSED",
        const std::string& env_value = "") {
  rcss::ChildProcess p(std::move(args), rcss::environment_with(env_name, env_value), dir, "run.log");
  const std::optional<int> status = p.wait(60s);
  return {status.value_or(-1), p.log()};
}

const std::vector<std::string> kBinaries = {FS_TRAINER_BINARY, FS_AGENT_BINARY, FS_SIMPLESOCCER_BINARY};

TEST(Cli, EveryBinaryAnswersVersionWithTheVersionAndCommit) {
  const test_support::ScratchDir dir("cli");
  for (const std::string& b : kBinaries) {
    const Ran r = run({b, "--version"}, dir.path());
    EXPECT_EQ(r.status, 0) << b << ": " << r.log;
    const std::string name = fs::path(b).filename().string();
    EXPECT_EQ(r.log.rfind(name + " " FS_VERSION " (git ", 0), 0u) << r.log;
    EXPECT_NE(r.log.find(")\n"), std::string::npos) << r.log;
  }
}

TEST(Cli, UsageErrorsExitTwoAndNameTheOption) {
  const test_support::ScratchDir dir("cli");
  const std::string champion = test_support::source_path("rulesets/table5-champion.rules");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{FS_TRAINER_BINARY}, "A subcommand is required"},
      {{FS_TRAINER_BINARY, "evolve", "--frob"}, "--frob"},
      {{FS_TRAINER_BINARY, "evolve"}, "give --config FILE or --resume DIR"},
      {{FS_TRAINER_BINARY, "play", "--ruleset", champion, "--games", "0"}, "--games"},
      {{FS_TRAINER_BINARY, "play", "--ruleset", "no-such.rules"}, "--ruleset: no such file: no-such.rules"},
      {{FS_TRAINER_BINARY, "play", "--ruleset", champion, "--seed", "-1"}, "--seed"},
      {{FS_TRAINER_BINARY, "play", "--ruleset", champion, "--env", "mars"}, "--env"},
      {{FS_TRAINER_BINARY, "--log-level", "loud", "rules", "print", champion}, "--log-level"},
      {{FS_AGENT_BINARY, "--ruleset", champion}, "--team is required"},
      {{FS_AGENT_BINARY, "--team", "T", "--ruleset", champion, "--unums", "3-1"}, "--unums"},
      {{FS_AGENT_BINARY, "--team", "T", "--ruleset", champion, "--client-version", "3"}, "--client-version"},
      {{FS_AGENT_BINARY, "--team", "T"}, "--ruleset is required"},
      {{FS_AGENT_BINARY, "--team", "T", "--coach-only", "--players", "3"}, "--players excludes --coach-only"},
      {{FS_AGENT_BINARY, "--team", "T", "--coach-only", "--coach-port", "0"}, "--coach-only takes no"},
      {{FS_SIMPLESOCCER_BINARY, "demo"}, "--replay is required"},
      {{FS_SIMPLESOCCER_BINARY, "demo", "--replay", "r", "--seed", "x"}, "--seed"},
  };
  for (const auto& [args, said] : cases) {
    const Ran r = run(args, dir.path());
    const std::string name = fs::path(args.front()).filename().string();
    EXPECT_EQ(r.status, 2) << args.back() << ": " << r.log;
    EXPECT_EQ(r.log.rfind(name + ": error: ", 0), 0u) << r.log;
    EXPECT_NE(r.log.find(said), std::string::npos) << said << " in: " << r.log;
  }
}

TEST(Cli, ABadInputFileExitsOneAndNamesThePlace) {
  const test_support::ScratchDir dir("cli");
  std::ofstream(dir.path() / "bad.yaml") << "name: bad\ntrials: [1\n";
  std::ofstream(dir.path() / "bad.rules") << "IF Ball IS Nowhere THEN Kick\n";
  const Ran evolve = run({FS_TRAINER_BINARY, "evolve", "--config", "bad.yaml", "--out", "x"}, dir.path());
  EXPECT_EQ(evolve.status, 1) << evolve.log;
  EXPECT_NE(evolve.log.find("trainer: error: "), std::string::npos) << evolve.log;
  EXPECT_NE(evolve.log.find("bad.yaml:"), std::string::npos) << evolve.log;
  const Ran rules = run({FS_TRAINER_BINARY, "rules", "print", "bad.rules"}, dir.path());
  EXPECT_EQ(rules.status, 1) << rules.log;
  EXPECT_NE(rules.log.find("bad.rules:1:"), std::string::npos) << rules.log;
  const Ran agent = run({FS_AGENT_BINARY, "--team", "T", "--ruleset", "bad.rules"}, dir.path());
  EXPECT_EQ(agent.status, 1) << agent.log;
  EXPECT_NE(agent.log.find("agent: error: "), std::string::npos) << agent.log;
  EXPECT_NE(agent.log.find("bad.rules:1:"), std::string::npos) << agent.log;
}

TEST(Cli, WarningsAndNotesAreOneLinePerMessageInOneFormat) {
  const test_support::ScratchDir dir("cli");
  const Ran r = run({FS_TRAINER_BINARY, "evolve", "--config",
                     test_support::source_path("trainer/configs/chapter4/table5.yaml"), "--trials", "1",
                     "--generations", "1", "--out", "x"},
                    dir.path());
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_NE(r.log.find("trainer: info: run folder: x"), std::string::npos) << r.log;
  // --log-level warn keeps the notes out
  const Ran quiet = run({FS_TRAINER_BINARY, "--log-level", "warn", "evolve", "--config",
                         test_support::source_path("trainer/configs/chapter4/table5.yaml"), "--trials", "1",
                         "--generations", "1", "--out", "y"},
                        dir.path());
  ASSERT_EQ(quiet.status, 0) << quiet.log;
  EXPECT_EQ(quiet.log.find("trainer: info:"), std::string::npos) << quiet.log;
}

// A relative path not found from the current folder is looked up in $FUZZY_SOCCER_DATA (and
// then in the installed share/fuzzy-soccer, which the package test covers).
TEST(Cli, DataPathsAreFoundWhereTheDataLives) {
  const test_support::ScratchDir dir("cli");
  const std::vector<std::string> args = {FS_TRAINER_BINARY, "play",
                                         "--ruleset",       "rulesets/table5-champion.rules",
                                         "--config",        "trainer/configs/chapter4/table5.yaml",
                                         "--games",         "3"};
  const Ran without = run(args, dir.path());
  EXPECT_EQ(without.status, 2) << without.log;
  const Ran with = run(args, dir.path(), "FUZZY_SOCCER_DATA", test_support::source_path(""));
  EXPECT_EQ(with.status, 0) << with.log;
  EXPECT_NE(with.log.find("3 games: "), std::string::npos) << with.log;
}

}  // namespace

namespace {

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `trainer view` never writes its page over a file it reads: the game log, the per-cycle log
// beside it, or one given with --cycles (each would be lost to the page).
TEST(Cli, ViewRefusesAnOutputThatIsAnInput) {
  const test_support::ScratchDir dir("cli");
  fs::copy_file(test_support::source_path("tests/view/fixtures/v5.rcg"), dir.path() / "g.rcg");
  fs::copy_file(test_support::source_path("tests/view/fixtures/cycles.csv"), dir.path() / "cycles.csv");
  const std::string game = contents(dir.path() / "g.rcg"), cycles = contents(dir.path() / "cycles.csv");
  for (const std::string out : {"g.rcg", "./g.rcg", "cycles.csv"}) {
    const Ran r = run({FS_TRAINER_BINARY, "view", "g.rcg", "--out", out}, dir.path());
    EXPECT_EQ(r.status, 2) << out << ": " << r.log;
    EXPECT_NE(r.log.find("--out " + out + " is the "), std::string::npos) << r.log;
  }
  EXPECT_EQ(contents(dir.path() / "g.rcg"), game);
  EXPECT_EQ(contents(dir.path() / "cycles.csv"), cycles);
  const Ran page = run({FS_TRAINER_BINARY, "view", "g.rcg", "--out", "g.html"}, dir.path());
  EXPECT_EQ(page.status, 0) << page.log;
}

}  // namespace

namespace {

// trainer calibrate refuses, before any server starts, options it cannot measure with (a
// real-time server would run its scripted cycles for minutes) and an --out it cannot write.
TEST(Cli, CalibrateRefusesWhatItCannotMeasureOrWriteBeforeStarting) {
  const test_support::ScratchDir dir("cli");
  const std::string game = test_support::source_path("server-configs/game.options");
  const auto start = std::chrono::steady_clock::now();
  const Ran realtime =
      run({FS_TRAINER_BINARY, "calibrate", "--out", "c.yaml", "--server-options", game}, dir.path());
  EXPECT_EQ(realtime.status, 1) << realtime.log;
  EXPECT_NE(realtime.log.find("game.options: needs server::synch_mode=true"), std::string::npos)
      << realtime.log;
  fs::create_directories(dir.path() / "folder");
  const Ran folder = run({FS_TRAINER_BINARY, "calibrate", "--out", "folder"}, dir.path());
  EXPECT_EQ(folder.status, 1) << folder.log;
  EXPECT_NE(folder.log.find("folder: cannot be written: it is a folder"), std::string::npos) << folder.log;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  EXPECT_FALSE(fs::exists(dir.path() / "c.yaml"));
}

}  // namespace

namespace {

// Everything logged passes one formatter that writes control characters as \xNN: a file name,
// a server's message or a team name cannot break a log line or drive the terminal.
TEST(Cli, LoggedTextHasItsControlCharactersEscaped) {
  const test_support::ScratchDir dir("cli");
  const std::string name = "odd\x1b[31m\nname.rules";
  fs::copy_file(test_support::source_path("rulesets/table5-champion.rules"), dir.path() / name);
  const Ran r =
      run({FS_AGENT_BINARY, "--team", "T", "--ruleset", name, "--port", "1", "--timeout", "0.2"}, dir.path());
  EXPECT_EQ(r.status, 1) << r.log;  // no server on port 1
  EXPECT_NE(r.log.find("agent: info: plays odd\\x1b[31m\\x0aname.rules"), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find('\x1b'), std::string::npos) << r.log;
}

}  // namespace
