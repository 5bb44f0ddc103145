// Evaluation on rcssserver. The live tests run only when RCSSSERVER names an executable
// rcssserver (17 or newer) and skip otherwise; the others need no server.
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <spdlog/spdlog.h>
#include <thread>

#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "robocup/evaluator.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::optional<std::string> live_server() {
  const char* b = std::getenv("RCSSSERVER");
  if (!b || !*b) return std::nullopt;
  return robocup::server_binary(b);
}

std::vector<std::string> training_options() {
  std::ifstream in(test_support::source_path("server-configs/training.options"));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return robocup::parse_options(text, "training.options");
}

// Fetches the ball (Goto Ball when no rule fires) and shoots at the goal once it is close.
const char* kShooter = "if Ball is VeryNear then KickTowardGoal VeryHigh\n";

robocup::RoboCupSetup live_setup(const std::string& binary, int servers) {
  robocup::RoboCupSetup s;
  s.player.membership = brain::default_membership(brain::Environment::RoboCup);
  s.player.default_action = skills::DefaultAction::Hunt1;
  s.pitch.server = {binary, training_options()};
  s.servers = servers;
  return s;
}

brain::RuleSet rules(const std::string& text) { return brain::parse_rules(text, "test rules", brain::SkillSet::chapter4()); }

TEST(Options, MalformedLineIsNamed) {
  EXPECT_EQ(robocup::parse_options("# c\n\nserver::a=1\n  server::b=x  \n", "f").size(), 2u);
  try {
    robocup::parse_options("server::a=1\nsynch_mode true\n", "training.options");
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

TEST(LiveSmoke, ShooterScores) {
  const auto binary = live_server();
  if (!binary) GTEST_SKIP() << "set RCSSSERVER to an rcssserver binary to run the live tests";
  spdlog::set_level(spdlog::level::warn);
  std::atomic<bool> stop{false};
  robocup::RoboCupEvaluator ev(live_setup(*binary, 1), stop);
  for (int i = 0; i < 5; ++i) {
    std::vector<robocup::EpisodeLog> log;
    const auto t0 = std::chrono::steady_clock::now();
    const ga::Evaluation e = ev.evaluate_rules(rules(kShooter), 100 + i, 0, &log, [&](const robocup::CycleRecord& r) {
      if (i > 0 || r.episode_cycle % 25) return;
      const auto sn = r.session->world().senses();
      const auto& pose = r.session->world().pose();
      std::printf("  %d pose (%.1f,%.1f,%.0f) valid %d ball %d %.1f/%.0f goal %d %.1f/%.0f kickable %d src %d cmd %s mode %s\n", r.episode_cycle,
                  pose.x, pose.y, pose.body, pose.valid, sn.percept.ball_visible, sn.percept.ball_distance, sn.percept.ball_direction,
                  sn.percept.goal_visible, sn.percept.goal_distance, sn.percept.goal_direction, sn.ball_kickable,
                  (int)r.session->player().last().source, r.commands->empty() ? "-" : r.commands->front().c_str(),
                  std::string(r.session->world().play_mode().text).c_str());
    });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("fitness %.4f goals %g kicks %g cycles %g end %s start (%.1f,%.1f) %.3f s\n", e.fitness, e.goals, e.kicks,
                e.ticks, std::string(robocup::word(log[0].result.end)).c_str(), log[0].result.start_x,
                log[0].result.start_y, s);
  }
}

}  // namespace
