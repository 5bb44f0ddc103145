// Playing back what the trainer wrote: every rule file it writes carries the player it was
// evolved as, reads back the same, and plays the same copied alone to another folder; the
// agent says what it plays and refuses a bad profile without falling back to defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"
#include "rcss/server.hpp"
#include "run/evolve.hpp"
#include "run/play.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A short run whose player differs from the defaults in every profile key but the mode.
fs::path evolve_run(const fs::path& dir) {
  brain::Membership m = brain::default_membership(brain::Environment::SimpleSoccer);
  m.toward_half_width = 12.5;
  m.distance_sets[1].c += 0.25;  // VeryNear, a little wider
  write(dir / "custom.yaml", brain::membership_yaml(m, ""));
  write(dir / "run.yaml", "base: " + test_support::source_path("trainer/configs/chapter4/table5.yaml") +
                              "\ntrials: 2\nga:\n  population: 40\n  generations: 10\n"
                              "player:\n  default_action: hunt2\n  unseen: zero\n  ties: last_rule\n"
                              "  directional: true\n  membership: custom.yaml\n");
  run::EvolveOptions o;
  o.config = (dir / "run.yaml").string();
  o.out = (dir / "run").string();
  o.threads = 1;
  EXPECT_EQ(run::evolve(o), 0);
  return dir / "run";
}

run::PlaySummary play(const fs::path& rules, const std::string& config = {}, int games = 30,
                      std::uint64_t seed = 5) {
  run::PlayOptions o;
  o.ruleset = rules.string();
  o.config = config;
  o.games = games;
  o.seed = seed;
  return run::play(o, false);
}

TEST(Playback, TrainerWrittenFilesPlayTheSameCopiedAlone) {
  const test_support::ScratchDir dir("playback");
  const fs::path run = evolve_run(dir.path());
  fs::create_directories(dir.path() / "elsewhere");
  for (const char* name : {"best.rules", "trial-01/best.rules", "trial-02/best.rules"}) {
    const std::string text = brain::read_text_file(run / name);
    const profile::RuleFile f = profile::parse_rule_file(text, name);
    ASSERT_TRUE(f.has_profile) << name;
    EXPECT_EQ(profile::to_text(f), text) << name;
    EXPECT_EQ(f.profile.default_action, skills::DefaultAction::Hunt2);
    EXPECT_TRUE(f.profile.directional);
    ASSERT_TRUE(f.profile.membership) << name;
    EXPECT_EQ(f.profile.membership->toward_half_width, 12.5);

    // Alone, without the experiment it came from, it plays as in its run.
    const fs::path alone = dir.path() / "elsewhere" / "copy.rules";
    fs::copy_file(run / name, alone, fs::copy_options::overwrite_existing);
    const run::PlaySummary in_run = play(run / name, (run / "config.yaml").string());
    const run::PlaySummary copied = play(alone);
    EXPECT_EQ(copied.mean_fitness, in_run.mean_fitness) << name;
    EXPECT_EQ(copied.goals_per_game, in_run.goals_per_game) << name;
    EXPECT_EQ(copied.kicks_per_game, in_run.kicks_per_game) << name;
    // Without its profile the same rules play as another player.
    write(alone, brain::to_text(f.rules));
    const run::PlaySummary bare = play(alone);
    std::printf(
        "%s: in its run %.4f (%.2f kicks), copied alone %.4f, without its profile %.4f (%.2f kicks)\n", name,
        in_run.mean_fitness, in_run.kicks_per_game, copied.mean_fitness, bare.mean_fitness,
        bare.kicks_per_game);
    EXPECT_TRUE(bare.mean_fitness != in_run.mean_fitness || bare.kicks_per_game != in_run.kicks_per_game)
        << name;
  }
}

// Issue 40, item 12: a rule file evolved in a SimpleSoccer other than the default (chapter 6's
// 90-degree, 5-cell view) and copied alone played in the default one. Its profile records the
// world it was evolved in, so alone it plays as with its run's config.yaml.
TEST(Playback, AFileEvolvedInAnotherSimpleSoccerPlaysThereCopiedAlone) {
  const test_support::ScratchDir dir("world");
  write(dir.path() / "run.yaml",
        "base: " + test_support::source_path("trainer/configs/chapter6/ha1/exp05.yaml") +
            "\ntrials: 2\nga:\n  population: 40\n  generations: 10\n");
  run::EvolveOptions e;
  e.config = (dir.path() / "run.yaml").string();
  e.out = (dir.path() / "run").string();
  e.threads = 1;
  ASSERT_EQ(run::evolve(e), 0);
  const fs::path run = dir.path() / "run";
  const simplesoccer::Config chapter6 =
      simplesoccer::load_config(test_support::source_path("simplesoccer/config/chapter6.yaml"));
  fs::create_directories(dir.path() / "alone");
  const fs::path alone = dir.path() / "alone" / "best.rules";
  fs::copy_file(run / "best.rules", alone);
  const profile::RuleFile f = profile::load_rule_file(alone.string());
  ASSERT_EQ(f.profile.world, profile::World::SimpleSoccer);
  EXPECT_EQ(f.profile.simulator, chapter6);

  // 100 games from seed 1, as `trainer play` plays by default.
  const run::PlaySummary in_run = play(run / "best.rules", (run / "config.yaml").string(), 100, 1);
  const run::PlaySummary copied = play(alone, {}, 100, 1);
  // The default SimpleSoccer, where the file alone played before it recorded its own.
  const run::PlaySummary in_default =
      play(alone, test_support::source_path("trainer/configs/chapter4/table5.yaml"), 100, 1);
  std::printf(
      "goals a game: with its config.yaml %.3f, copied alone %.3f, in the default SimpleSoccer %.3f\n",
      in_run.goals_per_game, copied.goals_per_game, in_default.goals_per_game);
  EXPECT_EQ(copied.goals_per_game, in_run.goals_per_game);
  EXPECT_EQ(copied.kicks_per_game, in_run.kicks_per_game);
  EXPECT_EQ(copied.mean_fitness, in_run.mean_fitness);
  EXPECT_NE(in_default.goals_per_game, in_run.goals_per_game);

  // Given an experiment of another world, it plays there and says so in one line naming both.
  const std::string table5 = test_support::source_path("trainer/configs/chapter4/table5.yaml");
  rcss::ChildProcess other(
      {FS_TRAINER_BINARY, "play", "--ruleset", alone.string(), "--games", "3", "--config", table5},
      rcss::environment_with("FS_UNUSED", ""), dir.path(), "other.log");
  ASSERT_EQ(other.wait(60s), std::optional<int>(0)) << other.log();
  EXPECT_NE(
      other.log().find("warning: " + alone.string() + ": evolved in another SimpleSoccer than " + table5 +
                       "'s (vision.angle 90, there 135; vision.length 5, there 15; game.goal_target 0, "
                       "there 10): playing " +
                       table5 + "'s"),
      std::string::npos)
      << other.log();
  // Alone it says nothing of its world; with a profile from before it recorded one, it warns.
  rcss::ChildProcess quiet({FS_TRAINER_BINARY, "play", "--ruleset", alone.string(), "--games", "3"},
                           rcss::environment_with("FS_UNUSED", ""), dir.path(), "quiet.log");
  ASSERT_EQ(quiet.wait(60s), std::optional<int>(0)) << quiet.log();
  EXPECT_EQ(quiet.log().find("warning"), std::string::npos) << quiet.log();
  profile::RuleFile old = f;
  old.profile.world = profile::World::Unknown;
  write(alone, profile::to_text(old));
  ASSERT_NE(brain::read_text_file(alone).find("#| profile: 1\n"), std::string::npos);
  rcss::ChildProcess unknown({FS_TRAINER_BINARY, "play", "--ruleset", alone.string(), "--games", "3"},
                             rcss::environment_with("FS_UNUSED", ""), dir.path(), "unknown.log");
  ASSERT_EQ(unknown.wait(60s), std::optional<int>(0)) << unknown.log();
  EXPECT_NE(
      unknown.log().find("warning: " + alone.string() +
                         ": its profile (version 1) does not record the SimpleSoccer it was evolved in"),
      std::string::npos)
      << unknown.log();
  EXPECT_EQ(play(alone, {}, 100, 1).goals_per_game, in_default.goals_per_game);  // as before: the default one
}

TEST(Playback, SeedsCarryTheRunsPlayer) {
  const test_support::ScratchDir dir("seeds");
  const fs::path source = evolve_run(dir.path());
  run::EvolveOptions o;
  o.config = (dir.path() / "run.yaml").string();
  o.out = (dir.path() / "seeded").string();
  o.seed_from = {source.string()};
  o.threads = 1;
  ASSERT_EQ(run::evolve(o), 0);
  const std::string text = brain::read_text_file(dir.path() / "seeded/seeds/01.rules");
  const profile::RuleFile seed = profile::parse_rule_file(text, "01.rules");
  ASSERT_TRUE(seed.has_profile);
  EXPECT_EQ(seed.profile,
            profile::parse_rule_file(brain::read_text_file(source / "best.rules"), "b").profile);
  EXPECT_EQ(profile::to_text(seed), text);
}

// A run folder written before rule files carried profiles (seeds of bare rules, no
// `directional` key in its config.yaml) resumes, and what it writes now carries the profile.
TEST(Playback, RunFoldersFromBeforeProfilesResume) {
  const test_support::ScratchDir dir("old-run");
  const fs::path old = dir.path() / "run";
  fs::copy(test_support::source_path("tests/profile/fixtures/run-before-profiles"), old,
           fs::copy_options::recursive);
  run::EvolveOptions r;
  r.resume = old.string();
  r.threads = 1;
  ASSERT_EQ(run::evolve(r), 0);
  for (const char* name : {"best.rules", "trial-01/best.rules", "trial-02/best.rules"}) {
    const std::string text = brain::read_text_file(old / name);
    const profile::RuleFile f = profile::parse_rule_file(text, name);
    EXPECT_TRUE(f.has_profile) << name;
    EXPECT_EQ(f.profile.default_action, skills::DefaultAction::Hunt1) << name;
    EXPECT_FALSE(f.profile.membership) << name;  // the shipped functions, as the run's config named them
  }
}

// The agent binary, run against a port where no server listens: it reads its rule file first.
struct Agent {
  explicit Agent(const fs::path& dir, std::vector<std::string> args) {
    args.insert(args.begin(), {FS_AGENT_BINARY, "--team", "T", "--host", "127.0.0.1", "--port",
                               std::to_string(rcss::free_base_port()), "--timeout", "0.2"});
    rcss::ChildProcess child(args, rcss::environment_with("FS_UNUSED", ""), dir, "agent.log");
    code = child.wait(20s);
    log = child.log();
  }
  std::optional<int> code;
  std::string log;
};

TEST(Playback, AgentSaysWhatItPlays) {
  const test_support::ScratchDir dir("agent");
  const std::string champion = test_support::source_path("rulesets/table5-champion.rules");
  const Agent with_profile(dir.path(), {"--ruleset", champion, "--default-action", "hunt3"});
  EXPECT_NE(with_profile.log.find("plays " + champion +
                                  ": default action hunt3, mode emulation, membership default "
                                  "(rulesets/membership/robocup.yaml), directional false (the file's "
                                  "profile, --default-action overrides the profile's hunt1)"),
            std::string::npos)
      << with_profile.log;
  write(dir.path() / "bare.rules", "if Ball is At then Kick High\n");
  const Agent bare(dir.path(), {"--ruleset", (dir.path() / "bare.rules").string()});
  EXPECT_NE(bare.log.find("default action hunt1, mode emulation, membership default "
                          "(rulesets/membership/robocup.yaml), directional false (defaults: the file "
                          "has no profile)"),
            std::string::npos)
      << bare.log;
}

TEST(Playback, BadProfilesStopTheAgentAndTheTrainer) {
  const test_support::ScratchDir dir("bad");
  std::string text = brain::read_text_file(test_support::source_path("rulesets/table5-champion.rules"));
  const std::size_t at = text.find("#| membership: default");
  ASSERT_NE(at, std::string::npos);
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"#| membership: gone.yaml", "bad.rules:" + std::to_string(line) + ":"},
      {"#| membership: default\n#| colour: red", "bad.rules:" + std::to_string(line + 1) + ":"},
      {"#| membership: [default", "bad.rules:"},
  };
  for (const auto& [replacement, expected] : cases) {
    std::string bad = text;
    bad.replace(at, std::string("#| membership: default").size(), replacement);
    write(dir.path() / "bad.rules", bad);
    const std::string file = (dir.path() / "bad.rules").string();
    const Agent agent(dir.path(), {"--ruleset", file});
    EXPECT_EQ(agent.code, std::optional<int>(1)) << agent.log;
    EXPECT_NE(agent.log.find("agent: error: " + file.substr(0, file.size() - 9)), std::string::npos)
        << agent.log;
    EXPECT_NE(agent.log.find(expected), std::string::npos) << replacement << ": " << agent.log;
    EXPECT_EQ(agent.log.find("plays "), std::string::npos) << agent.log;
    rcss::ChildProcess play({FS_TRAINER_BINARY, "play", "--ruleset", file, "--games", "1"},
                            rcss::environment_with("FS_UNUSED", ""), dir.path(), "play.log");
    EXPECT_EQ(play.wait(20s), std::optional<int>(1)) << play.log();
    EXPECT_NE(play.log().find(expected), std::string::npos) << replacement << ": " << play.log();
  }
}

// With both a profile and an experiment, the profile wins and each differing key is named.
TEST(Playback, PlayWarnsWhereTheExperimentsPlayerDiffers) {
  const test_support::ScratchDir dir("warn");
  const std::string champion = test_support::source_path("rulesets/table5-champion.rules");
  write(dir.path() / "hunt2.yaml",
        "base: " + test_support::source_path("trainer/configs/chapter4/table5.yaml") +
            "\nplayer:\n  default_action: hunt2\n  ties: last_rule\n");
  rcss::ChildProcess play({FS_TRAINER_BINARY, "play", "--ruleset", champion, "--games", "30", "--config",
                           (dir.path() / "hunt2.yaml").string()},
                          rcss::environment_with("FS_UNUSED", ""), dir.path(), "play.log");
  ASSERT_EQ(play.wait(60s), std::optional<int>(0)) << play.log();
  EXPECT_NE(play.log().find(
                "warning: " + champion +
                ": the profile's default_action is hunt1, the experiment's hunt2: playing the profile's"),
            std::string::npos)
      << play.log();
  EXPECT_NE(play.log().find("the profile's ties is first_rule, the experiment's last_rule"),
            std::string::npos)
      << play.log();
  // It played the profile: the same as without the experiment.
  run::PlayOptions o;
  o.ruleset = champion;
  o.games = 30;
  const std::string alone = std::to_string(run::play(o, false).goals_per_game).substr(0, 4);
  EXPECT_NE(play.log().find("30 games: " + alone), std::string::npos) << alone << "\n" << play.log();
}

}  // namespace
