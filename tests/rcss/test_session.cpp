// The session's cycle discipline over real captures: each (think) gets at most one body
// command and exactly one (done), which comes last.
#include <gtest/gtest.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include "brain/rule_text.hpp"
#include "fixture.hpp"
#include "rcss/session.hpp"
#include "support.hpp"

namespace {

struct Replay {
  int thinks = 0, moves = 0, actions = 0;
  std::vector<std::string> sent;
};

Replay replay(const char* file, rcss::SessionConfig config = {}) {
  rcss::Session s(rcss_test::thesis_engine(), config);
  Replay r;
  std::vector<std::string> out;
  for (const auto& line : rcss_test::read_capture(file)) {
    if (!line.from_server) continue;
    s.handle(line.text, out);
    const bool think = line.text == "(think)";
    if (think) ++r.thinks;
    int body = 0, done = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (rcss_test::is_body_command(out[i])) ++body;
      if (out[i] == "(done)") {
        ++done;
        EXPECT_EQ(i + 1, out.size()) << "(done) must come last";
      }
      if (out[i].rfind("(move", 0) == 0)
        ++r.moves;
      else if (rcss_test::is_body_command(out[i]))
        ++r.actions;
      r.sent.push_back(out[i]);
    }
    EXPECT_LE(body, 1) << "cycle " << line.cycle;
    EXPECT_EQ(done, think ? 1 : 0) << line.text.substr(0, 40);
  }
  EXPECT_TRUE(s.synch());
  EXPECT_TRUE(s.connected());
  return r;
}

TEST(Session, SynchCyclesV19) {
  const Replay r = replay("player_init_v19.txt");
  EXPECT_EQ(r.thinks, 38);  // 8 before kick-off, then cycles 1-30
  EXPECT_EQ(r.moves, 1);    // once before kick-off
  EXPECT_EQ(r.sent.front(), "(move -10 0)");
  EXPECT_GT(r.actions, 20);  // plays after kick-off
}

TEST(Session, SynchCyclesV7) {
  const Replay r = replay("player_init_v7.txt");
  EXPECT_GT(r.thinks, 30);
  EXPECT_EQ(r.moves, 1);
  EXPECT_GT(r.actions, 20);
}

TEST(Session, GoalEpisodeMovesAgainAfterTheGoal) {
  rcss::SessionConfig c;
  c.start_x = -5;
  const Replay r = replay("goal_episode.txt", c);
  // before kick-off and in the goal_l pause. This capture's move count never rises (its client
  // did not move), so each move is sent again: in the 4 rounds left before play_on, and 15
  // times (the most) in the pause.
  EXPECT_EQ(r.moves, 1 + 4 + 1 + 15);
  EXPECT_GT(r.actions, 5);
}

// A player frozen by its tackle when the half ends ignores its move (seen on rcssserver 19): the
// sense_body's move count does not rise, and the move is sent again until it does.
TEST(Session, AMoveTheServerIgnoredIsSentAgain) {
  rcss::SessionConfig c;
  c.start_x = -20;
  rcss::Session s(rcss_test::thesis_engine(), c);
  std::vector<std::string> out;
  s.handle("(init l 4 before_kick_off)", out);
  s.handle("(server_param (synch_mode 1))", out);
  const auto round = [&](int moves_done) {
    out.clear();
    s.handle("(sense_body 300 (speed 0 0) (head_angle 0) (turn 0) (move " + std::to_string(moves_done) + "))",
             out);
    s.handle("(think)", out);
    return std::count_if(out.begin(), out.end(),
                         [](const std::string& m) { return m.rfind("(move", 0) == 0; });
  };
  EXPECT_EQ(round(3), 1);  // the move
  EXPECT_EQ(round(3), 1);  // not carried out: again
  EXPECT_EQ(round(3), 1);
  EXPECT_EQ(round(4), 0);  // carried out
  EXPECT_EQ(round(4), 0);
}

TEST(Session, RefusalAndTimeOver) {
  rcss::Session s(rcss_test::thesis_engine(), {});
  std::vector<std::string> out;
  s.handle("(error no_more_team)", out);
  ASSERT_TRUE(s.refused());
  EXPECT_EQ(*s.refused(), "no_more_team");
  rcss::Session t(rcss_test::thesis_engine(), {});
  t.handle("(init r 2 before_kick_off)", out);
  EXPECT_EQ(t.world().side(), rcss::Side::Right);
  EXPECT_EQ(t.world().pose().body, 180);
  t.handle("(hear 6000 referee time_over)", out);
  EXPECT_TRUE(t.finished());
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "(bye)");
  t.handle("garbage(", out);  // skipped, no crash
  EXPECT_EQ(t.stats().ignored, 1);
}

TEST(Session, HelloAndGaussianSee) {
  rcss::SessionConfig c;
  c.team = "TeamA";
  c.goalie = true;
  c.gaussian_see = true;
  rcss::Session s(rcss_test::thesis_engine(), c);
  EXPECT_EQ(s.hello(), "(init TeamA (version 19) (goalie))");
  std::vector<std::string> out;
  s.handle("(init l 1 before_kick_off)", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "(gaussian_see)");
  s.handle("(ok gaussian_see)", out);
  EXPECT_EQ(s.world().noise().kind, rcss::SeeNoise::Gaussian);
  c.reconnect_unum = 3;
  EXPECT_EQ(rcss::Session(rcss_test::thesis_engine(), c).hello(), "(reconnect TeamA 3)");
}

// Real-time servers send no (think): the player decides on each sense_body.
TEST(Session, DecidesOnSenseBodyWithoutSynchMode) {
  rcss::Session s(rcss_test::thesis_engine(), {});
  std::vector<std::string> out;
  s.handle("(init l 1 play_on)", out);
  s.handle("(server_param (synch_mode 0))", out);
  int body = 0;
  for (int t = 1; t <= 5; ++t) {
    s.handle("(sense_body " + std::to_string(t) + " (speed 0 0) (head_angle 0) (turn 0))", out);
    for (const auto& c : out) body += rcss_test::is_body_command(c);
    EXPECT_TRUE(std::none_of(out.begin(), out.end(), [](const std::string& c) { return c == "(done)"; }));
  }
  EXPECT_EQ(body, 5);  // ball unseen: a random hunt turn each cycle
}

// A server parameter the player's arithmetic needs, sent as nan or out of range, keeps its
// default (with a warning) instead of turning every later turn into (turn 0).
TEST(Session, NonFiniteServerParametersKeepTheirDefaults) {
  rcss::Session s(rcss_test::thesis_engine(), {});
  std::vector<std::string> out;
  int replaced = 0;
  for (const auto& line : rcss_test::read_capture("player_init_v19.txt")) {
    if (!line.from_server) continue;
    std::string text = line.text;
    for (const char* name : {"(inertia_moment ", "(player_decay ", "(ball_decay "}) {
      const bool params = text.rfind("(server_param", 0) == 0 || text.rfind("(player_type", 0) == 0;
      const auto at = params ? text.find(name) : std::string::npos;
      if (at == std::string::npos) continue;
      const auto value = at + std::string(name).size();
      text.replace(value, text.find(')', value) - value, "nan");
      ++replaced;
    }
    s.handle(text, out);
  }
  EXPECT_EQ(replaced, 3 + 2 * 18);  // server_param, and every player_type
  EXPECT_EQ(s.world().physics().inertia_moment, 5);
  EXPECT_DOUBLE_EQ(s.world().physics().decay, 0.4);
}

// Whatever a server sends, the agent's log shows it with control bytes escaped and cut short.
TEST(Session, LogsShowServerTextEscapedAndShort) {
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  rcss::Session s(rcss_test::thesis_engine(), {});
  std::vector<std::string> out;
  s.handle(
      "(error \x1b[2J\x07"
      "bell)",
      out);  // within a datagram's 8 KB
  s.handle("(warning " + std::string(7000, 'w') + "\x1b)", out);
  spdlog::set_default_logger(previous);
  const std::string log = captured.str();
  EXPECT_FALSE(log.empty());
  EXPECT_EQ(log.find('\x1b'), std::string::npos);
  EXPECT_EQ(log.find('\x07'), std::string::npos);
  EXPECT_LT(log.size(), 2000u) << log.substr(0, 300);
}

// A rule set's Shoot on rcssserver: the player at (40, 0) facing their goal (placed by the flags
// it sees), the ball at its feet, their goalkeeper at (51, 4): the kick goes to the far side of
// the goal, and to the other side for a keeper at (51, -4).
TEST(Session, ShootKicksAwayFromTheirGoalkeeper) {
  const brain::Engine engine(brain::parse_rules("if Ball is At then Shoot VeryHigh", "test"),
                             brain::default_membership(brain::Environment::RoboCup));
  const std::string flags =
      "((f g r t) 14.3 -29) ((f g r b) 14.3 29) ((f r 0) 17.5 0) ((f r t 10) 20.2 -30) ((f r b 10) 20.2 30) "
      "((f r t 20) 26.6 -49) ((f r b 20) 26.6 49) ((b) 0.5 0)";
  const std::string body =
      " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0)"
      " (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
  const auto kick = [&](const std::string& keeper) {
    rcss::SessionConfig c;
    c.directional = true;
    rcss::Session session(engine, c);
    std::vector<std::string> out;
    session.handle("(init l 7 play_on)", out);
    for (int t = 1; t <= 2; ++t) {
      out.clear();
      session.handle("(sense_body " + std::to_string(t) + body, out);
      session.handle("(see " + std::to_string(t) + " " + flags + " ((p \"HELIOS\" 1 goalie) " + keeper + "))",
                     out);
      session.handle("(think)", out);
    }
    const auto k =
        std::find_if(out.begin(), out.end(), [](const std::string& x) { return x.rfind("(kick ", 0) == 0; });
    return k == out.end() ? std::string() : *k;
  };
  const std::string left = kick("11.7 20"), right = kick("11.7 -20");
  ASSERT_EQ(left.rfind("(kick ", 0), 0u) << left;
  ASSERT_EQ(right.rfind("(kick ", 0), 0u) << right;
  const auto direction = [](const std::string& k) { return std::stod(k.substr(k.rfind(' ') + 1)); };
  EXPECT_LT(direction(left), -15) << left;  // toward (52.5, -5.6), 25 degrees left
  EXPECT_GT(direction(right), 15) << right;
}

}  // namespace
