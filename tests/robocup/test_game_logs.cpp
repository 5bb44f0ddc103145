// `trainer play --env robocup --log-dir DIR`: each game leaves its folder with the server's game
// log, our per-cycle log, the provenance and the page that plays the game back. Live: runs when
// RCSSSERVER names an rcssserver binary; game.yaml's reading back needs no server.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"
#include "run/play.hpp"
#include "support/live_server.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"
#include "support/yaml_strings.hpp"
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

// game.yaml is written by YAML::Emitter: the rule set's path, its header lines, the server's
// binary, version and isolation read back as they were, whatever YAML syntax they hold; so do the
// player profile (custom membership functions too), the seeds, the start and the outcome.
TEST(GameYaml, EveryStringReadsBackUnchanged) {
  const test_support::ScratchDir dir("game-yaml");
  brain::Membership m = brain::default_membership(brain::Environment::RoboCup);
  m.toward_half_width = 0.1 + 0.2;  // a number whose shortest form has 17 digits
  robocup::EpisodeResult result;
  result.goals = 2;
  result.kicks = 17;
  result.cycles = 1200;
  result.end = robocup::EpisodeEnd::TargetGoals;
  result.start_x = -31.4159;
  result.start_y = 0.1 + 0.2;
  for (const std::string& s : test_support::kYamlHostileStrings) {
    run::GameProvenance p;
    p.ruleset = "runs/" + s + "/trial-01/" + s + ".rules";
    p.ruleset_header = {s, "best of all trials of experiment t (trial-01): " + s, "fitness 0.5 # goals 2"};
    p.has_profile = s.size() % 2 == 0;
    p.player.default_action = skills::DefaultAction::Hunt2;
    if (p.has_profile) p.player.membership = m;
    p.server = "/opt/" + s + "/bin/rcssserver";
    p.server_version = "rcssserver-19.0.0 " + s;
    p.isolation = s;
    p.play_seed = (1ull << 53) + 1;
    const std::string text = run::game_yaml(p, 42, result, 1.0 / 3);
    const brain::ConfigNode root = brain::ConfigNode::parse(text, "game.yaml");
    EXPECT_EQ(root["ruleset"].text(), p.ruleset) << text;
    ASSERT_EQ(root["ruleset_header"].size(), p.ruleset_header.size()) << text;
    for (std::size_t i = 0; i < p.ruleset_header.size(); ++i)
      EXPECT_EQ(root["ruleset_header"].at(i).text(), p.ruleset_header[i]) << text;
    EXPECT_EQ(root["server"].text(), p.server) << text;
    EXPECT_EQ(root["server_version"].text(), p.server_version) << text;
    EXPECT_EQ(root["isolation"].text(), p.isolation) << text;
    EXPECT_EQ(profile::read_profile(root["player"], dir.path()), p.player) << text;
    EXPECT_EQ(root["play_seed"].text(), std::to_string(p.play_seed));
    EXPECT_EQ(root["game_seed"].integer_in(0, 100), 42);
    EXPECT_EQ(root["start"].at(0).number(), result.start_x);
    EXPECT_EQ(root["start"].at(1).number(), result.start_y);
    EXPECT_EQ(root["goals"].integer_in(0, 100), 2);
    EXPECT_EQ(root["kicks"].integer_in(0, 100), 17);
    EXPECT_EQ(root["cycles"].integer_in(0, 10000), 1200);
    EXPECT_EQ(root["end"].word(robocup::kEpisodeEndWords), robocup::EpisodeEnd::TargetGoals);
    EXPECT_EQ(root["fitness"].number(), 1.0 / 3);
  }
}

}  // namespace
