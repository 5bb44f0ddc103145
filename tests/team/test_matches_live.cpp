// `tools/matches`, as a user runs it: two small teams of our agents play a series of two short
// matches at once (-j 2) on the real rcssserver; each score and the means are printed, and the
// same command run again resumes from the summaries on disk instead of playing again.
// Live: runs when RCSSSERVER names an rcssserver binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "support/live_server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"
#include "support/shell.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;

using test_support::run_shell;

std::string team(const std::string& name) {
  return std::string(FS_AGENT_BINARY) + " --team " + name + " --players 2 --ruleset " +
         test_support::source_path("rulesets/table5-champion.rules") + " --port {port} --log-level warn";
}

TEST(Live, ASeriesOfMatchesPrintsTheMeansAndResumes) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir scratch("fs-matches");
  const fs::path dir = scratch.path() / "series";
  const std::string command = "RCSSSERVER='" + binary + "' TRAINER='" + FS_TRAINER_BINARY + "' " +
                              test_support::source_path("tools/matches") + " -j 2 2 '" + dir.string() +
                              "' '" + team("Ours") + "' '" + team("Theirs") + "' server::half_time=3 2>&1";
  const auto [out, code] = run_shell(command);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("1: Ours "), std::string::npos) << out;
  EXPECT_NE(out.find("2: Ours "), std::string::npos) << out;
  EXPECT_NE(out.find(" Theirs after 60 cycles"), std::string::npos) << out;  // two halves of 30
  EXPECT_NE(out.find("2 matches\nOurs: "), std::string::npos) << out;
  EXPECT_NE(out.find("\nTheirs: "), std::string::npos) << out;
  EXPECT_NE(out.find(" shots and "), std::string::npos) << out;
  EXPECT_NE(out.find("goals per 1,000 of them: "), std::string::npos) << out;
  EXPECT_NE(out.find("set plays dropped by the referee: "), std::string::npos) << out;
  EXPECT_NE(out.find("\nOurs set plays: "), std::string::npos) << out;  // its kick-off at least
  EXPECT_NE(out.find(" a match; Ours had the ball next after "), std::string::npos) << out;
  EXPECT_NE(out.find("\nOurs shots a match: within 16 m of the goal "), std::string::npos) << out;
  EXPECT_NE(out.find("\nTheirs shots a match: within 16 m of the goal "), std::string::npos) << out;
  EXPECT_NE(out.find("\nOurs kicks in play in its own half: "), std::string::npos) << out;
  EXPECT_NE(out.find("\nTheirs kicks in play in its own half: "), std::string::npos) << out;
  EXPECT_NE(out.find("\nOurs had the ball (its kick last): "), std::string::npos) << out;
  EXPECT_NE(out.find("\nTheirs had the ball (its kick last): "), std::string::npos) << out;
  for (const char* k : {"1", "2"}) EXPECT_TRUE(fs::exists(dir / k / "summary.txt")) << k;

  // again: nothing is played (a server would write a second game log), the same is printed
  const fs::file_time_type before = fs::last_write_time(dir / "2" / "summary.txt");
  const auto [again, again_code] = run_shell(command);
  EXPECT_EQ(again_code, 0) << again;
  EXPECT_EQ(again, out);
  EXPECT_EQ(fs::last_write_time(dir / "2" / "summary.txt"), before);

  const auto [bad, bad_code] = run_shell(test_support::source_path("tools/matches") + " two x a b 2>&1");
  EXPECT_EQ(bad_code, 2);
  EXPECT_NE(bad.find("N must be a whole number"), std::string::npos) << bad;
  const auto [bad_j, bad_j_code] =
      run_shell(test_support::source_path("tools/matches") + " -j 0 2 x a b 2>&1");
  EXPECT_EQ(bad_j_code, 2);
  EXPECT_NE(bad_j.find("-j takes a whole number"), std::string::npos) << bad_j;
}

// A series told to stop (SIGTERM to tools/matches, as a batch system or `kill PID` does) stops
// the match under way and everything it started, and says how to resume.
TEST(Live, ASeriesToldToStopLeavesNothingRunning) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir scratch("fs-matches-stop");
  const fs::path dir = scratch.path() / "series";
  const std::string mark = "FS_TEST_MARK=matches-stop-" + std::to_string(::getpid());
  const std::string command =
      mark + " RCSSSERVER='" + binary + "' TRAINER='" + FS_TRAINER_BINARY + "' " +
      test_support::source_path("tools/matches") + " 2 '" + dir.string() + "' '" + team("Ours") + "' '" +
      team("Theirs") + "' >'" + dir.string() +
      ".log' 2>&1 & m=$!; sleep 4; kill -TERM $m; wait $m; echo \"status $?\"; cat '" + dir.string() +
      ".log'";
  const auto [out, code] = run_shell(command);
  EXPECT_NE(out.find("status 130"), std::string::npos) << out;
  EXPECT_NE(out.find("interrupted; run the same command to resume"), std::string::npos) << out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!test_support::marked_processes(mark).empty() && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(test_support::marked_processes(mark).empty()) << out;
  EXPECT_FALSE(fs::exists(dir / "1" / "summary.txt"));
}

}  // namespace
