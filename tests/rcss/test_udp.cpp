// A test UDP peer on 127.0.0.1 plays the server: it answers the init from a second port, as
// rcssserver does, replays a captured server transcript cycle by cycle and records what the
// agent sends back where.
#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <memory>
#include <thread>

#include "fixture.hpp"
#include "rcss/client.hpp"
#include "rcss/coach.hpp"
#include "rcss/connection.hpp"
#include "support.hpp"

namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;

struct Peer {
  asio::io_context io;
  udp::socket init_port{io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)};
  udp::socket player_port{io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)};
  udp::endpoint client;
  std::vector<std::string> on_init_port, on_player_port;

  std::optional<std::string> receive(udp::socket& s, std::chrono::milliseconds timeout) {
    pollfd fd{s.native_handle(), POLLIN, 0};
    if (::poll(&fd, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    std::array<char, 9000> buf{};
    const std::size_t n = s.receive_from(asio::buffer(buf), client);
    std::string text(buf.data(), n);
    EXPECT_FALSE(text.empty());
    if (!text.empty()) {
      EXPECT_EQ(text.back(), '\0') << "datagrams are NUL-terminated";
      text.pop_back();
    }
    return text;
  }
  void send(const std::string& text) { player_port.send_to(asio::buffer(text + '\0'), client); }
  std::uint16_t port() const { return init_port.local_endpoint().port(); }
};

// Replays the server side of `file`; after each (think) waits for the agent's (done).
void serve(Peer& p, const std::string& file, int& thinks, int& violations) {
  const auto init = p.receive(p.init_port, 3000ms);
  if (!init) return;
  p.on_init_port.push_back(*init);
  for (const auto& line : rcss_test::read_capture(file)) {
    if (!line.from_server) continue;
    p.send(line.text);
    if (line.text != "(think)") continue;
    ++thinks;
    int body = 0;
    for (;;) {
      const auto c = p.receive(p.player_port, 2000ms);
      if (!c) {
        ++violations;
        break;
      }
      p.on_player_port.push_back(*c);
      body += rcss_test::is_body_command(*c);
      if (*c == "(done)") break;
    }
    if (body > 1) ++violations;
    while (const auto stray = p.receive(p.init_port, 0ms)) p.on_init_port.push_back(*stray);
  }
  p.send("(hear 9999 referee time_over)");
  while (const auto c = p.receive(p.player_port, 500ms)) p.on_player_port.push_back(*c);
}

TEST(Udp, ReplayedCaptureFollowsThePortSwitchAndTheCycleDiscipline) {
  Peer peer;
  int thinks = 0, violations = 0;
  std::thread server([&] { serve(peer, "player_init_v19.txt", thinks, violations); });
  rcss::SessionConfig c;
  c.team = "TeamA";
  rcss::Session session(rcss_test::thesis_engine(), c);
  rcss::ClientOptions o;
  o.port = peer.port();
  o.init_timeout = o.silence_timeout = 3000ms;
  std::atomic<bool> stop{false};
  const rcss::ClientResult r = rcss::run_client(session, o, stop);
  server.join();
  EXPECT_EQ(r.outcome, rcss::Outcome::GameOver) << r.message;
  ASSERT_EQ(peer.on_init_port.size(), 1u) << "only the init goes to the well-known port";
  EXPECT_EQ(peer.on_init_port[0], "(init TeamA (version 19))");
  EXPECT_EQ(thinks, 38);
  EXPECT_EQ(violations, 0);
  ASSERT_FALSE(peer.on_player_port.empty());
  EXPECT_EQ(peer.on_player_port.front(), "(move -10 0)");
  EXPECT_EQ(peer.on_player_port.back(), "(bye)");
}

TEST(Udp, UnreachableServerFailsQuickly) {
  std::uint16_t port;
  {
    Peer closed;  // a port nobody listens on once this scope ends
    port = closed.port();
  }
  rcss::Session session(rcss_test::thesis_engine(), {});
  rcss::ClientOptions o;
  o.port = port;
  o.init_timeout = 300ms;
  std::atomic<bool> stop{false};
  const auto start = std::chrono::steady_clock::now();
  const rcss::ClientResult r = rcss::run_client(session, o, stop);
  EXPECT_EQ(r.outcome, rcss::Outcome::Unreachable);
  EXPECT_NE(r.message.find("no answer"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  EXPECT_EQ(rcss::exit_code(r.outcome), 1);
}

// A team waits for the server's answer once, not once per player.
TEST(Udp, UnreachableServerFailsATeamQuickly) {
  std::uint16_t port;
  {
    Peer closed;
    port = closed.port();
  }
  std::vector<std::unique_ptr<rcss::Session>> players;
  std::vector<rcss::Session*> team;
  for (int u = 1; u <= 11; ++u) {
    players.push_back(std::make_unique<rcss::Session>(rcss_test::thesis_engine(), rcss::SessionConfig{}));
    team.push_back(players.back().get());
  }
  rcss::ClientOptions o;
  o.port = port;
  o.init_timeout = 300ms;
  std::atomic<bool> stop{false};
  const auto start = std::chrono::steady_clock::now();
  const std::vector<rcss::ClientResult> r = rcss::run_team(team, o, stop);
  ASSERT_EQ(r.size(), 11u);
  for (const rcss::ClientResult& x : r) EXPECT_EQ(x.outcome, rcss::Outcome::Unreachable);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

TEST(Udp, SilentServerAndRefusal) {
  for (const bool refuse : {false, true}) {
    Peer peer;
    std::thread server([&] {
      if (!peer.receive(peer.init_port, 3000ms)) return;
      peer.send(refuse ? "(error no_more_team)" : "(init l 1 before_kick_off)");
    });
    rcss::Session session(rcss_test::thesis_engine(), {});
    rcss::ClientOptions o;
    o.port = peer.port();
    o.silence_timeout = 300ms;
    std::atomic<bool> stop{false};
    const rcss::ClientResult r = rcss::run_client(session, o, stop);
    server.join();
    EXPECT_EQ(r.outcome, refuse ? rcss::Outcome::Refused : rcss::Outcome::Silent) << r.message;
    if (refuse) {
      EXPECT_NE(r.message.find("no_more_team"), std::string::npos);
    }
  }
}

TEST(Udp, StopSaysBye) {
  Peer peer;
  std::atomic<bool> stop{false};
  std::thread server([&] {
    if (!peer.receive(peer.init_port, 3000ms)) return;
    peer.send("(init l 1 before_kick_off)");
    stop = true;
    while (const auto c = peer.receive(peer.player_port, 1000ms)) peer.on_player_port.push_back(*c);
  });
  rcss::Session session(rcss_test::thesis_engine(), {});
  rcss::ClientOptions o;
  o.port = peer.port();
  const rcss::ClientResult r = rcss::run_client(session, o, stop);
  server.join();
  EXPECT_EQ(r.outcome, rcss::Outcome::Interrupted);
  ASSERT_FALSE(peer.on_player_port.empty());
  EXPECT_EQ(peer.on_player_port.back(), "(bye)");
}

TEST(Udp, RefusesToSendOversizedDatagrams) {
  rcss::Connection c("127.0.0.1", 9);
  EXPECT_THROW(c.send(std::string(8191, 'x')), std::length_error);
  EXPECT_THROW(rcss::Connection("no.such.host.invalid", 6000), std::runtime_error);
}

}  // namespace

// The online coach joins, reads the player types offered, asks for the chosen ones and reports
// each answer, the server's warnings included; then it says bye.
TEST(Udp, TheCoachAsksForTheChosenPlayerTypes) {
  Peer peer;
  std::vector<std::string> commands;
  std::thread server([&] {
    const auto init = peer.receive(peer.init_port, 3000ms);
    if (!init) return;
    commands.push_back(*init);
    peer.send("(init l ok)");
    peer.send("(server_param (player_speed_max 1.05))");
    peer.send("(player_param (player_types 3)(pt_max 1))");
    const std::array<const char*, 3> rates{"0.006", "0.005", "0.007"};
    for (std::size_t id = 0; id < rates.size(); ++id)
      peer.send("(player_type (id " + std::to_string(id) + ")(dash_power_rate " + rates[id] +
                ")(player_decay 0.4)(effort_max 1)(player_speed_max 1.05))");
    while (const auto c = peer.receive(peer.player_port, 1000ms)) {
      commands.push_back(*c);
      if (c->rfind("(change_player_type 3 ", 0) == 0)
        peer.send("(warning no_such_player)");
      else if (c->rfind("(change_player_type ", 0) == 0)
        peer.send("(ok change_player_type " + c->substr(20, c->size() - 21) + ")");
      if (*c == "(bye)") break;
    }
  });
  rcss::CoachOptions o;
  o.port = peer.port();
  o.team = "Ours";
  std::vector<double> fastest_first;
  const rcss::CoachResult r = rcss::run_coach(o, [&](const std::vector<rcss::PlayerPhysics>& types) {
    for (const rcss::PlayerPhysics& t : types) fastest_first.push_back(t.top_speed());
    return std::vector<std::pair<int, int>>{{2, 2}, {1, 0}, {3, 1}};
  });
  server.join();
  EXPECT_EQ(commands.front(), "(init Ours (version 19))");
  ASSERT_EQ(fastest_first.size(), 3u);
  EXPECT_NEAR(fastest_first[2], 1.05, 1e-9);  // 0.7 a cycle, capped at player_speed_max
  EXPECT_NEAR(fastest_first[1], 0.5 / 0.6, 1e-9);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "2 2, 1 0, (warning no_such_player)");
  ASSERT_EQ(commands.size(), 5u);
  EXPECT_EQ(commands[1], "(change_player_type 2 2)");
  EXPECT_EQ(commands.back(), "(bye)");
}

TEST(Udp, ACoachNobodyAnswersSaysSo) {
  Peer peer;  // listening, never answering
  rcss::CoachOptions o;
  o.port = peer.port();
  o.team = "Ours";
  o.timeout = 300ms;
  bool asked = false;
  const rcss::CoachResult r = rcss::run_coach(o, [&](const std::vector<rcss::PlayerPhysics>&) {
    asked = true;
    return std::vector<std::pair<int, int>>{};
  });
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(asked);
  EXPECT_NE(r.message.find("no answer from the online-coach port 127.0.0.1:" + std::to_string(o.port)),
            std::string::npos)
      << r.message;
}
