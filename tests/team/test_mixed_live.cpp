// `tools/mixed-team` as a user runs it, under tools/match: one short match (two halves of 150
// cycles) of two mixed teams, helios-base's 1-8 with our 9-11 (helios-base's online coach)
// against our 1-8 with helios-base's 9-11 (ours, `agent --coach-only`). Every player joins as
// the number its side was given (the server's own log says which: helios-base speaks protocol
// 18, we speak 19), numbers 1 are the goalies, no player is answered with an (error ...) (nor a
// coach, but for helios-base's coach's own freeform race), each team has one online coach,
// which put all eleven on the types it asked for before the kick-off (ours those
// team::choose_types picks), and nothing started outlives the match.
// Live: runs when RCSSSERVER names an rcssserver binary and HELIOS helios-base's folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "brain/text_io.hpp"
#include "rcss/messages.hpp"
#include "rcss/world.hpp"
#include "support/game_log_start.hpp"
#include "support/live_server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"
#include "support/shell.hpp"
#include "support/source_path.hpp"
#include "team/formation.hpp"

namespace {

namespace fs = std::filesystem;

using test_support::run_shell;

fs::path only_file(const fs::path& dir, const std::string& extension) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == extension) return e.path();
  return {};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The lines of `text` that hold `part`.
std::string lines_with(const std::string& text, const std::string& part) {
  std::string found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (has(line, part)) found += line + "\n";
  return found;
}

// The processes still running (zombies aside) with an argument that names `port`: "P" or "...=P".
std::vector<std::string> running_on(int port) {
  const std::string p = std::to_string(port);
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(test_support::kProc)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = test_support::proc_text(e.path() / "cmdline");
    std::istringstream args(cmdline);
    bool named = false;
    for (std::string a; std::getline(args, a, '\0');)
      named = named || a == p || (a.size() > p.size() && a.ends_with("=" + p));
    if (named && !test_support::gone(std::stoi(name))) found.push_back(name + ": " + cmdline);
  }
  return found;
}

std::string mixed(const std::string& ours, const std::string& name) {
  return test_support::source_path("tools/mixed-team") + " --ours " + ours + " --team " + name +
         " --ruleset " + test_support::source_path("rulesets/table5-champion.rules") + " --port {port}";
}

TEST(Live, MixedTeamsOfOursAndHeliosBaseJoinWithTheirNumbers) {
  FS_REQUIRE_LIVE_SERVER(binary);
  FS_REQUIRE_HELIOS(helios);
  ASSERT_TRUE(fs::is_regular_file(fs::path(helios) / "sample_player")) << "HELIOS=" << helios;
  const test_support::ScratchDir scratch("fs-mixed");
  const fs::path dir = scratch.path() / "match";
  const std::string env = "RCSSSERVER='" + binary + "' TRAINER='" + FS_TRAINER_BINARY + "' AGENT='" +
                          FS_AGENT_BINARY + "' HELIOS='" + helios + "' ";
  const auto [out, code] =
      run_shell(env + test_support::source_path("tools/match") + " '" + dir.string() + "' '" +
                mixed("9-11", "MixA") + "' '" + mixed("1-8", "MixB") + "' server::half_time=15 2>&1");
  ASSERT_EQ(code, 0) << out;
  std::printf("[   live   ] %s", out.c_str());
  // both halves played: the referee ends a half only once a set play called on its last cycle
  // has been taken (a foul at cycle 299 ended this match at 301)
  const std::size_t after = out.find(" MixB after ");
  ASSERT_NE(after, std::string::npos) << out;
  EXPECT_GE(std::stoi(out.substr(after + 12)), 300) << out;
  const std::string left = brain::read_text_file(dir / "left.log", "left log");
  const std::string right = brain::read_text_file(dir / "right.log", "right log");
  const std::string server = brain::read_text_file(dir / "server.log", "server log");

  // each number joined from the side it belongs to, as the script says
  for (int u = 1; u <= 11; ++u) {
    const std::string n = std::to_string(u);
    EXPECT_TRUE(
        has(server, "A new (v" + std::string(u <= 8 ? "18" : "19") + ") player (MixA " + n + ") connected."))
        << "MixA " << u << "\n"
        << server;
    EXPECT_TRUE(
        has(server, "A new (v" + std::string(u <= 8 ? "19" : "18") + ") player (MixB " + n + ") connected."))
        << "MixB " << u << "\n"
        << server;
    EXPECT_TRUE(
        has(u <= 8 ? left : right, (u <= 8 ? "MixA" : "MixB") + std::string(": init ok.  unum: ") + n))
        << u;
    EXPECT_TRUE(has(u <= 8 ? right : left, (u <= 8 ? "joined as MixB " : "joined as MixA ") + n +
                                               (u <= 8 ? " on side r" : " on side l")))
        << u;
  }
  EXPECT_TRUE(has(left, "tools/mixed-team: helios-base's goalie joined team MixA as numbers 1\n")) << left;
  EXPECT_TRUE(has(left, "tools/mixed-team: helios-base's 2-8 joined team MixA as numbers 2 3 4 5 6 7 8\n"));
  EXPECT_TRUE(has(left, "tools/mixed-team: ours 9-11 joined team MixA as numbers 9 10 11\n")) << left;
  EXPECT_TRUE(has(right, "tools/mixed-team: ours 1-8 joined team MixB as numbers 1 2 3 4 5 6 7 8\n"))
      << right;
  EXPECT_TRUE(has(right, "tools/mixed-team: helios-base's 9-11 joined team MixB as numbers 9 10 11\n"))
      << right;

  // Nobody was answered with an (error ...): helios-base's players print "recv error message
  // [...]", its coach "recv (error ...)", ours "rcssserver error: ...". Nor did the server fail to
  // parse a command, nor did our players warn (of a number not theirs, say). The one error left
  // aside is helios-base's coach's own: it judges whether it may say a freeform message by the
  // play mode it last heard, so one sent in the cycle play resumes is refused
  // (cannot_say_freeform_while_playon), whoever its players are.
  const auto errors = [](const std::string& log) {
    std::string found;
    std::istringstream in(lines_with(log, "error"));
    for (std::string line; std::getline(in, line);)
      if (!has(line, " coach: ") || !has(line, "recv (error cannot_say_freeform_while_playon)"))
        found += line + "\n";
    return found;
  };
  for (const std::string* log : {&left, &right}) {
    EXPECT_EQ(errors(*log), "") << *log;
    EXPECT_EQ(lines_with(*log, "agent: warning"), "");
  }
  EXPECT_EQ(lines_with(server, "Error parsing"), "") << server;

  // one online coach a team, each putting all eleven on the types it asked for before the kick-off
  EXPECT_TRUE(has(server, "online coach (MixA) connected.")) << server;
  EXPECT_TRUE(has(server, "online coach (MixB) connected.")) << server;
  const fs::path rcg = only_file(dir, ".rcg"), rcl = only_file(dir, ".rcl");
  ASSERT_FALSE(rcg.empty() || rcl.empty()) << "no game or text log in " << dir;
  std::map<std::string, std::map<int, int>> asked;  // team, number: type
  std::map<std::string, int> coaches;
  std::istringstream text(brain::read_text_file(rcl, "text log"));
  for (std::string line; std::getline(text, line);) {
    for (const std::string team : {"MixA", "MixB"}) {
      const std::string from = "\tRecv " + team + "_Coach: (";
      const std::size_t at = line.find(from);
      if (at == std::string::npos) continue;
      const std::string command = line.substr(at + from.size());
      if (command.rfind("init ", 0) == 0) ++coaches[team];
      int unum = 0, type = 0;
      if (line.rfind("0,", 0) == 0 &&
          std::sscanf(command.c_str(), "change_player_type %d %d)", &unum, &type) == 2)
        asked[team][unum] = type;
    }
  }
  EXPECT_EQ(coaches["MixA"], 1);
  EXPECT_EQ(coaches["MixB"], 1);
  const auto [types, first_show] = test_support::read_game_log_start(brain::read_text_file(rcg, "game log"));
  ASSERT_FALSE(first_show.empty()) << "no show at time 1 in " << rcg;
  const auto ours = team::choose_types(team::default_formation(), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, types);
  EXPECT_EQ(asked["MixB"], (std::map<int, int>(ours.begin(), ours.end())));
  for (const auto& [team, side] : {std::pair<std::string, char>{"MixA", 'l'}, {"MixB", 'r'}}) {
    EXPECT_EQ(asked[team].size(), 11u) << team;
    for (int u = 1; u <= 11; ++u) {
      const std::string player = "((" + std::string(1, side) + " " + std::to_string(u) + ") ";
      const std::size_t at = first_show.find(player);
      ASSERT_NE(at, std::string::npos) << player;
      std::istringstream fields(first_show.substr(at + player.size()));
      int type = -1;
      std::string state;
      fields >> type >> state;
      if (asked[team].count(u)) {
        EXPECT_EQ(type, asked[team][u]) << team << " " << u;
      }
      EXPECT_EQ((std::stoi(state, nullptr, 16) & 0x8) != 0, u == 1)
          << team << " " << u << ": goalie state " << state;
    }
  }

  // every process of the match has ended (tools/match stops what is left by its process group)
  const std::size_t on = out.find("match on port ");
  ASSERT_NE(on, std::string::npos) << out;
  const int port = std::stoi(out.substr(on + 14));
  for (const int p : {port, port + 2}) EXPECT_EQ(running_on(p), std::vector<std::string>{}) << "port " << p;

  const auto [bad, bad_code] = run_shell(test_support::source_path("tools/mixed-team") +
                                         " --ours 11-9 --team T --ruleset x --port 6000 2>&1");
  EXPECT_EQ(bad_code, 2);
  EXPECT_TRUE(has(bad, "--ours: the range '11-9' runs backwards")) << bad;
}

}  // namespace
