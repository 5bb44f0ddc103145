// Two teams of our agents (`agent --players 11`) play 600 synch-mode cycles on a real rcssserver
// with the match options: every player stands at its formation spot at the kick-off, the
// kick-offs of both halves are taken 10-30 cycles after the call (the team in place, never
// later than 30), no player is answered with an (error ...), both exit 0, both teams' players say where the
// ball is (librcsc's format), and each team's coach has put its players on the player types it
// chose.
// Live: runs when RCSSSERVER names an rcssserver binary.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "brain/text_io.hpp"
#include "rcss/messages.hpp"
#include "rcss/say.hpp"
#include "rcss/server.hpp"
#include "rcss/world.hpp"
#include "support/game_log_start.hpp"
#include "support/live_server.hpp"
#include "support/source_path.hpp"
#include "team/formation.hpp"
#include "view/match.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::vector<std::string> match_options() {
  const std::string file = "server-configs/match.options";
  std::vector<std::string> o =
      rcss::parse_options(brain::read_text_file(test_support::source_path(file), "server options"), file);
  o.push_back("server::half_time=30");  // two halves of 300 cycles
  return o;
}

fs::path only_file(const fs::path& dir, const std::string& extension) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == extension) return e.path();
  return {};
}

// Where `side`'s player `unum` should stand at a kick-off, in the server's coordinates.
rcss::Spot kick_off_spot(char side, int unum, bool theirs_to_take) {
  const team::Formation& f = team::default_formation();
  rcss::Spot s = f.home[static_cast<std::size_t>(unum)];
  if (unum == f.kick_off_taker() && theirs_to_take) s = {-0.7, 0};
  return side == 'l' ? s : rcss::Spot{-s.x, -s.y};
}

TEST(Live, TwoTeamsPlayAMatchFromTheirFormations) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const rcss::ServerSettings settings{binary, match_options()};
  rcss::ServerProcess server(settings, rcss::free_base_port());
  const auto team = [&](const char* name) {
    return std::make_unique<rcss::ChildProcess>(
        std::vector<std::string>{FS_AGENT_BINARY, "--team", name, "--players", "11", "--ruleset",
                                 test_support::source_path("rulesets/table5-champion.rules"), "--port",
                                 std::to_string(server.port()), "--log-level", "warn"},
        rcss::environment_with("RCSS_CONF_DIR", server.dir().string()), server.dir(),
        std::string(name) + ".log");
  };
  const auto a = team("Ours");
  // all of the left team joins first (an init sent before the server listens is repeated after 1 s)
  std::this_thread::sleep_for(5s);
  const auto b = team("Theirs");
  std::optional<int> code_a, code_b;
  for (const auto until = std::chrono::steady_clock::now() + 120s;
       std::chrono::steady_clock::now() < until && (!code_a || !code_b);) {
    if (!code_a) code_a = a->wait(100ms);
    if (!code_b) code_b = b->wait(100ms);
  }
  EXPECT_EQ(code_a, std::optional<int>(0)) << a->log();
  EXPECT_EQ(code_b, std::optional<int>(0)) << b->log();
  for (const auto* t : {a.get(), b.get()})
    EXPECT_EQ(t->log().find("rcssserver error"), std::string::npos) << t->log();

  const fs::path rcg = only_file(server.dir(), ".rcg"), rcl = only_file(server.dir(), ".rcl");
  ASSERT_FALSE(rcg.empty()) << "no game log; server log:\n" << server.log_tail();
  const view::GameLog log = view::load_rcg(rcg.string());
  const std::vector<view::RefereeRecord> calls =
      view::parse_rcl_referee(brain::read_text_file(rcl, "text log"), rcl.string());
  const view::MatchSummary m = view::summarise(log, &calls);
  std::printf("[   live   ] %s", view::summary_text(m).c_str());
  EXPECT_EQ(m.cycles, 600);
  EXPECT_EQ(m.team_l, "Ours");

  // the first show of each half: one step after the kick-off, before anyone has run. (A player
  // still frozen by a tackle at half time ignores its move: it moves again once it can.)
  int checked = 0;
  for (const view::Show& s : log.shows) {
    if (s.time != 1 && s.time != 301) continue;
    const char kicker = s.time == 1 ? 'l' : 'r';
    EXPECT_EQ(s.players.size(), 22u) << "time " << s.time;
    for (const view::LoggedPlayer& p : s.players) {
      const rcss::Spot want = kick_off_spot(p.side, p.unum, p.side == kicker);
      EXPECT_LT(std::hypot(p.x - want.x, p.y - want.y), 0.5)
          << "time " << s.time << ": " << p.side << " " << p.unum << " at (" << p.x << ", " << p.y
          << "), its spot (" << want.x << ", " << want.y << ")";
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2) << "shows at times 1 and 301";
  int kick_offs = 0;
  for (const view::SetPlay& p : m.set_plays) {
    if (p.mode.rfind("kick_off_", 0) != 0) continue;
    ++kick_offs;
    EXPECT_FALSE(p.dropped) << p.mode << " at " << p.start;
    EXPECT_GE(p.cycles, 10) << p.mode << " at " << p.start << " took " << p.cycles << " cycles";
    EXPECT_LE(p.cycles, 31) << p.mode << " at " << p.start << " took " << p.cycles << " cycles";
  }
  EXPECT_GE(kick_offs, 2);

  // both teams' players say where the ball is, in librcsc's format, whole
  std::map<std::string, int> says;
  std::istringstream said(brain::read_text_file(rcl, "text log"));
  for (std::string line; std::getline(said, line);) {
    const std::size_t recv = line.find("\tRecv "), say = line.find(": (say \"");
    if (recv == std::string::npos || say == std::string::npos) continue;
    const std::string sayer = line.substr(recv + 6, line.find('_', recv) - recv - 6);
    const std::string message = line.substr(say + 8, line.rfind('"') - say - 8);
    ++says[sayer];
    EXPECT_EQ(rcss::say::decode(message, 3.0).understood, message.size()) << line;
  }
  EXPECT_GT(says["Ours"], 50);
  EXPECT_GT(says["Theirs"], 50);
  std::printf("[   live   ] says in 600 cycles: Ours %d, Theirs %d\n", says["Ours"], says["Theirs"]);

  // each team's coach put its players on the types team::choose_types picks from those offered
  const auto [types, first_show] = test_support::read_game_log_start(brain::read_text_file(rcg, "game log"));
  ASSERT_EQ(types.size(), 18u);
  const auto choice =
      team::choose_types(team::default_formation(), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, types);
  ASSERT_EQ(choice.size(), 11u);
  for (const char side : {'l', 'r'})
    for (const auto& [unum, type] : choice) {
      const std::string player = "((" + std::string(1, side) + " " + std::to_string(unum) + ") ";
      const std::size_t at = first_show.find(player);
      ASSERT_NE(at, std::string::npos) << player;
      EXPECT_EQ(std::stoi(first_show.substr(at + player.size())), type) << side << " " << unum;
    }
  for (const auto* t : {a.get(), b.get()}) EXPECT_EQ(t->log().find("coach:"), std::string::npos) << t->log();
}

}  // namespace
