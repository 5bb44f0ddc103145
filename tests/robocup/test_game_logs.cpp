// `trainer play --env robocup --log-dir DIR`: each game leaves its folder with the server's game
// log, our per-cycle log, the provenance and the page that plays the game back. Live: runs when
// RCSSSERVER names an rcssserver binary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "brain/text_io.hpp"
#include "run/play.hpp"
#include "support/live_server.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"
#include "view/page.hpp"

namespace {

namespace fs = std::filesystem;

TEST(Live, PlayWithLogDirWritesTheGameAndItsPage) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir dir("logdir");
  std::ofstream(dir.path() / "short.yaml") << "environment: robocup\nrobocup:\n  max_cycles: 150\n";
  setenv("RCSSSERVER", binary.c_str(), 1);
  run::PlayOptions o;
  o.ruleset = test_support::source_path("rulesets/table5-champion.rules");
  o.config = (dir.path() / "short.yaml").string();
  o.games = 1;
  o.log_dir = (dir.path() / "logs").string();
  o.isolation = rcss::Isolation::Off;
  run::play(o, false);
  const fs::path game = dir.path() / "logs/game-001";
  for (const char* f : {"game.rcg", "cycles.csv", "game.yaml", "game.html"})
    EXPECT_TRUE(fs::exists(game / f)) << f;
  const view::GameLog log = view::load_rcg((game / "game.rcg").string());
  const std::vector<view::PlayerCycle> cycles = view::load_cycles(game / "cycles.csv");
  EXPECT_GE(log.shows.size(), 150u);
  EXPECT_GE(cycles.size(), 150u);
  // The page holds the game and our player's log, as `trainer view` would write it.
  const std::string page = brain::read_text_file(game / "game.html");
  EXPECT_EQ(page, view::game_page(log, cycles, "game-001 of table5-champion.rules"));
}

}  // namespace
