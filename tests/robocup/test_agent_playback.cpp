// `agent` plays exactly what the trainer evolved: the agent binary, given only a rule file,
// scores as `trainer play --env robocup` does with the same file. The test is the offline
// trainer of the agent's games and runs them as the trainer's pitches run episodes (Table 8):
// the player placed at the same random start in its own half facing the goal it attacks, the
// ball on the centre spot, both placed again after each goal, the episode over at 10 goals, when
// the ball leaves the field or after 1200 cycles. (The pitch also ends an episode after 100
// cycles without a player action; this trainer cannot see the agent's commands and does not.)
// Runs when RCSSSERVER names an rcssserver binary.
#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "brain/text_io.hpp"
#include "evaluation/fitness.hpp"
#include "profile/rule_file.hpp"
#include "rcss/commands.hpp"
#include "rcss/connection.hpp"
#include "rcss/server.hpp"
#include "robocup/pitch.hpp"
#include "run/correlate.hpp"
#include "support/live_server.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using Kind = rcss::Message::Kind;

const char* kTeam = "FuzzySoccer";
constexpr int kEpisodes = 20;
constexpr std::uint64_t kSeed = 1;

struct Episodes {
  int played = 0, goals = 0;
};

// Plays `kEpisodes` episodes of the agent binary with `rules` on a server of its own.
Episodes agent_episodes(const std::string& binary, const std::string& rules) {
  rcss::ServerProcess server({binary, test_support::training_options()}, rcss::free_base_port());
  rcss::Connection trainer("127.0.0.1", static_cast<std::uint16_t>(server.port() + 1));
  rcss::Decoder decoder;
  for (const auto until = Clock::now() + 5s;;) {
    if (Clock::now() > until)
      throw std::runtime_error("rcssserver did not take the trainer:\n" + server.log());
    trainer.send(rcss::trainer_init_command(19));
    const auto r = trainer.receive(300ms);
    if (r && decoder.decode(*r).kind == Kind::Init) break;
  }
  trainer.send(rcss::ear_command(true));
  trainer.send(rcss::eye_command(true));
  rcss::ChildProcess agent({FS_AGENT_BINARY, "--host", "127.0.0.1", "--port", std::to_string(server.port()),
                            "--team", kTeam, "--ruleset", rules, "--log-level", "warn", "--timeout", "5"},
                           rcss::environment_with("RCSS_CONF_DIR", server.dir().string()), server.dir(),
                           "agent.log");
  Episodes e;
  bool seen = false, playing = false;
  int now = 0, start = 0, goals = 0;
  robocup::Placement at;
  const auto place = [&] {
    trainer.send(rcss::change_mode_command("play_on"));
    trainer.send(rcss::trainer_move_player(kTeam, 1, at.x, at.y, 0));
    trainer.send(rcss::trainer_move_ball(0, 0));
    trainer.send(rcss::recover_command());
  };
  const auto end_episode = [&] {
    e.goals += goals;
    ++e.played;
    playing = false;
  };
  while (e.played < kEpisodes) {
    const auto d = trainer.receive(5000ms);
    if (!d) throw std::runtime_error("rcssserver went silent; agent log:\n" + agent.log());
    const rcss::Message& m = decoder.decode(*d);
    if (m.kind == Kind::SeeGlobal) {
      now = m.time;
      for (const rcss::SeenObject& o : m.objects)
        seen = seen || (o.type == rcss::SeenObject::Type::Player && o.team == kTeam && o.unum == 1);
    } else if (m.kind == Kind::Hear && playing && m.hear.sender == rcss::Hear::Sender::Referee &&
               m.hear.referee.changes_mode) {
      const rcss::RefereeCall& c = m.hear.referee;
      if (c.mode == rcss::PlayMode::Goal && c.side == rcss::Side::Left) {
        if (++goals >= 10)
          end_episode();
        else
          place();
      } else if (robocup::stops_play(c)) {
        end_episode();
      }
    } else if (m.kind == Kind::Think) {
      if (playing && now - start >= 1200) end_episode();
      if (!playing && seen && e.played < kEpisodes) {
        at = robocup::start_placement(evaluation::game_seed(kSeed, e.played));
        place();
        playing = true;
        start = now;
        goals = 0;
      }
      trainer.send(rcss::done_command());
    }
  }
  return e;
}

// What `trainer play --env robocup` reports: goals per game over `kEpisodes` games.
double trainer_goals(const std::string& binary, const std::string& rules) {
  const test_support::ScratchDir dir("trainer-play");
  rcss::ChildProcess play({FS_TRAINER_BINARY, "play", "--env", "robocup", "--ruleset", rules, "--games",
                           std::to_string(kEpisodes), "--seed", std::to_string(kSeed), "--isolation", "off"},
                          rcss::environment_with("RCSSSERVER", binary), dir.path(), "play.log");
  const std::optional<int> code = play.wait(300s);
  if (code != std::optional<int>(0)) throw std::runtime_error("trainer play failed:\n" + play.log());
  std::smatch match;
  const std::string log = play.log();
  if (!std::regex_search(log, match, std::regex(R"((\d+) games: ([0-9.]+) goals per game)")))
    throw std::runtime_error("trainer play said no summary:\n" + log);
  return std::stod(match[2]);
}

void expect_same_play(const std::string& file) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const std::string rules = test_support::source_path(file);
  const double trainer = trainer_goals(binary, rules);
  const Episodes agent = agent_episodes(binary, rules);
  const double per_episode = static_cast<double>(agent.goals) / agent.played;
  std::printf("[   live   ] %s: agent %.2f goals per episode, trainer play %.2f (%d episodes each)\n",
              file.c_str(), per_episode, trainer, kEpisodes);
  EXPECT_GT(trainer, 0);
  EXPECT_NEAR(per_episode, trainer, 0.25 * trainer);
}

TEST(Live, AgentScoresAsTrainerPlayWithTheTable5Champion) {
  expect_same_play("rulesets/table5-champion.rules");
}

TEST(Live, AgentScoresAsTrainerPlayWithTheThesisRoboCupRuleSet) {
  expect_same_play("rulesets/thesis-robocup.rules");
}

// trainer correlate plays each rule file as its profile says, and writes its random rule sets
// with the experiment's player so that every row can be played again.
TEST(Live, CorrelatePlaysEachFileAsItsProfileSays) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir dir("correlate");
  const std::string champion = test_support::source_path("rulesets/table5-champion.rules");
  std::string text = brain::read_text_file(champion);
  text.replace(text.find("#| default_action: hunt1"), 24, "#| default_action: hunt3");
  const std::filesystem::path turner = dir.path() / "random-turn.rules";
  std::ofstream(turner) << text;
  run::CorrelateOptions o;
  o.rulesets = {champion, turner.string()};
  o.random = 2;
  o.games = 3;
  o.threads = 1;
  o.out = (dir.path() / "scores.csv").string();
  o.isolation = rcss::Isolation::Off;
  setenv("RCSSSERVER", binary.c_str(), 1);
  run::correlate(o);
  const std::string csv = brain::read_text_file(o.out);
  std::printf("[   live   ] %s", csv.c_str());
  // The same rules as Random Turn never reach the ball on rcssserver; as Goto Ball they score.
  const auto robocup_goals = [&](const std::string& name) {
    const std::size_t row = csv.find(name + ",");
    std::size_t at = row;
    for (int comma = 0; comma < 4; ++comma) at = csv.find(',', at) + 1;
    return std::stod(csv.substr(at, csv.find('\n', at) - at));
  };
  EXPECT_GT(robocup_goals(champion), 0);
  EXPECT_EQ(robocup_goals(turner.string()), 0);
  for (const char* name : {"random-1.rules", "random-2.rules"}) {
    const std::filesystem::path f = dir.path() / "scores-rules" / name;
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    const std::string written = brain::read_text_file(f);
    const profile::RuleFile r = profile::parse_rule_file(written, f.string());
    EXPECT_TRUE(r.has_profile);
    EXPECT_EQ(r.profile.default_action, skills::DefaultAction::Hunt1);  // the default experiment's player
    EXPECT_EQ(profile::to_text(r), written);
  }
}

// --baseline scores the same rule sets in a second SimpleSoccer against the same rcssserver scores.
TEST(Live, CorrelateWithABaselineScoresBothSimpleSoccersAgainstOneRcssserverRun) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const test_support::ScratchDir dir("correlate-baseline");
  run::CorrelateOptions o;
  o.config = test_support::source_path("trainer/configs/chapter5/calibrated-goto-ball.yaml");
  o.baseline = test_support::source_path("trainer/configs/chapter4/table5.yaml");
  o.random = 4;
  o.games = 2;
  o.threads = 1;
  o.out = (dir.path() / "scores.csv").string();
  o.isolation = rcss::Isolation::Off;
  setenv("RCSSSERVER", binary.c_str(), 1);
  const run::Correlation c = run::correlate(o);
  const std::string csv = brain::read_text_file(o.out);
  std::printf("[   live   ] %s", csv.c_str());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "rule_set,simplesoccer_fitness,simplesoccer_goals,robocup_fitness,robocup_goals,baseline_fitness,"
            "baseline_goals");
  EXPECT_EQ(c.rule_sets, 4);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), ','), 6 * 5);
  EXPECT_GE(c.baseline_fitness_rho, -1.0);
  EXPECT_LE(c.baseline_fitness_rho, 1.0);
}

}  // namespace
