// Integration tests against a real rcssserver. They run only when RCSSSERVER names an
// executable server binary (rcssserver 17 or newer) and skip otherwise.
//
// Each test starts its own server as a child process on free loopback ports (base P chosen by
// binding port 0 on 127.0.0.1, then P, P+1, P+2 for player, trainer and online coach), with
// the options of server-configs/training.options (synch mode, offline trainer with referee),
// RCSS_CONF_DIR and the working directory in a fresh temporary directory. A guard kills the
// server by its PID when the test ends, failed assertions included.
//
// The test itself is the offline trainer: (ear on) and (eye on), so it gets (see_global T ...)
// and (think) every cycle and must answer (done) like the player, which keeps the synch-mode
// server in lock step with both clients. The player is the agent's own client loop
// (run_client with the thesis's RoboCup rule set) on a second thread, or the `agent` binary
// as a second child process.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rcss/client.hpp"
#include "rcss/commands.hpp"
#include "rcss/connection.hpp"
#include "rcss/server.hpp"
#include "support.hpp"
#include "support/live_server.hpp"
#include "support/source_path.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using test_support::training_options;

using rcss::environment_with;
using rcss::free_base_port;
using Child = rcss::ChildProcess;

// One rcssserver on base port `port` with the training options, in a scratch directory.
struct ServerProcess : rcss::ServerProcess {
  ServerProcess(const std::string& binary, std::uint16_t port)
      : rcss::ServerProcess({binary, training_options()}, port) {}
};

// The offline trainer on the coach port.
struct Trainer {
  explicit Trainer(std::uint16_t coach_port) : link("127.0.0.1", coach_port) {}
  // Sends (init (version 19)) until (init ok) comes back; false after `timeout`.
  bool join(ServerProcess& server, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline && server.running()) {
      link.send(rcss::trainer_init_command(19));
      for (auto r = link.receive(300ms); r; r = link.receive(300ms))
        if (decoder.decode(*r).kind == rcss::Message::Kind::Init) return true;
    }
    return false;
  }
  const rcss::Message* receive(std::chrono::milliseconds timeout) {
    const auto r = link.receive(timeout);
    return r ? &decoder.decode(*r) : nullptr;
  }
  rcss::Connection link;
  rcss::Decoder decoder;
};

// A started server with the trainer joined; retries with new ports if the chosen ones were
// taken before the server bound them.
struct Live {
  std::unique_ptr<ServerProcess> server;
  std::unique_ptr<Trainer> trainer;

  explicit Live(const std::string& binary) {
    for (int attempt = 0; attempt < 3; ++attempt) {
      trainer.reset();
      server = std::make_unique<ServerProcess>(binary, free_base_port());
      trainer = std::make_unique<Trainer>(static_cast<std::uint16_t>(server->port() + 1));
      if (trainer->join(*server, 5000ms)) return;
      std::fprintf(stderr, "rcssserver did not answer the trainer on port %d; log:\n%s\n", server->port() + 1,
                   server->log().c_str());
    }
    throw std::runtime_error("rcssserver did not start");
  }
  ~Live() {
    trainer.reset();
    server.reset();  // kills the server
  }
};

// The agent's client loop on its own thread; stopped (bye) and joined on destruction.
struct PlayerThread {
  std::atomic<bool> stop{false};
  rcss::ClientResult result;
  std::thread thread;
  void start(rcss::Session& session, rcss::ClientOptions options) {
    thread = std::thread([this, &session, options] {
      try {
        result = rcss::run_client(session, options, stop);
      } catch (const std::exception& e) {
        result = {rcss::Outcome::Unreachable, e.what()};
      }
    });
  }
  void finish() {  // says bye and joins
    stop = true;
    if (thread.joinable()) thread.join();
  }
  ~PlayerThread() { finish(); }
};

struct Pose {
  double x, y, body;
};

struct Errors {
  int n = 0;
  double sum = 0, worst = 0, heading_worst = 0;
  void add(double e, double h) {
    ++n;
    sum += e;
    worst = std::max(worst, e);
    heading_worst = std::max(heading_worst, std::abs(h));
  }
  double mean() const { return n ? sum / n : 0; }
};

const char* kTeam = "FuzzyLive";

// Where the trainer puts the player (body direction in degrees) and the still ball at kick-off.
struct Placement {
  double player_x, player_y, player_body, ball_x, ball_y;
};

// What the trainer saw: the player's global pose each cycle after kick-off and the first
// cycle in which the placed ball had moved (kicked or run into).
struct Watch {
  int kick_off = -1, touched = -1, cycles = 0, now = 0;
  double touch_distance = 0;  // ball to player then
  std::map<int, std::vector<Pose>> truth;
};

// The trainer's side of a game: kicks off once the player is on the pitch, places player and
// ball, then records see_global and answers every (think) with (done) until `enough` says so
// (checked on each think; the last think stays unanswered). False when the server went silent.
bool run_trainer(Trainer& trainer, const Placement& at, Watch& w,
                 const std::function<bool(const Watch&)>& enough) {
  const auto deadline = Clock::now() + 30s;
  Pose player{};
  bool player_seen = false;
  while (Clock::now() < deadline) {
    const rcss::Message* m = trainer.receive(3000ms);
    if (!m) return false;
    if (m->kind == rcss::Message::Kind::SeeGlobal) {
      w.now = m->time;
      player_seen = false;
      const rcss::SeenObject* ball = nullptr;
      for (const rcss::SeenObject& o : m->objects) {
        if (o.type == rcss::SeenObject::Type::Ball) ball = &o;
        if (o.type == rcss::SeenObject::Type::Player && o.team == kTeam && o.unum == 1) {
          player_seen = true;
          player = {o.x, o.y, o.body_direction};
          if (w.kick_off >= 0 && m->time > w.kick_off) w.truth[m->time].push_back(player);
        }
      }
      // The placed ball lies still until the player kicks it or runs into it.
      if (ball && player_seen && w.kick_off >= 0 && m->time > w.kick_off && w.touched < 0 &&
          (std::hypot(ball->x - at.ball_x, ball->y - at.ball_y) > 1e-3 ||
           std::hypot(ball->vx, ball->vy) > 1e-3)) {
        w.touched = m->time;
        w.touch_distance = std::hypot(ball->x - player.x, ball->y - player.y);
      }
      continue;
    }
    if (m->kind != rcss::Message::Kind::Think) continue;
    ++w.cycles;
    if (w.kick_off < 0 && player_seen) {
      w.kick_off = w.now;
      trainer.link.send(rcss::change_mode_command("play_on"));
      trainer.link.send(rcss::trainer_move_player(kTeam, 1, at.player_x, at.player_y, at.player_body));
      trainer.link.send(rcss::trainer_move_ball(at.ball_x, at.ball_y));
    }
    if (w.kick_off >= 0 && enough(w)) return true;
    trainer.link.send(rcss::done_command());
  }
  return true;
}

// The agent (the thesis's RoboCup rule set) plays from a place the trainer chose: its
// estimate at every see matches the trainer's global view of the same cycle within the bound
// of the captured-see test (test_localise.cpp: within 0.5 m, mean under 0.2 m, heading within
// 2 degrees), and it reaches the still ball 15 m away and touches it within 200 cycles.
TEST(Live, AgentLocalisesAndTouchesTheBall) {
  FS_REQUIRE_LIVE_SERVER(binary);
  const auto started = Clock::now();
  spdlog::set_level(std::getenv("LIVE_DEBUG") ? spdlog::level::debug : spdlog::level::warn);
  Live live(binary);
  Trainer& trainer = *live.trainer;
  trainer.link.send(rcss::ear_command(true));
  trainer.link.send(rcss::eye_command(true));

  // The player's side: the world model's pose at every see with a fix, and its kick count.
  std::map<int, std::vector<Pose>> estimates;  // written by the player thread until joined
  std::map<int, int> kicks;
  rcss::Decoder watch;
  rcss::SessionConfig config;
  config.team = kTeam;
  // The thesis player's rules act only on a kickable ball or a near goal; with its Random Turn
  // default it would never leave its place. Goto Ball (Hunt1) makes it fetch the ball.
  config.default_action = skills::DefaultAction::Hunt1;
  rcss::Session session(rcss_test::thesis_engine(), config);
  rcss::ClientOptions options;
  options.port = live.server->port();
  options.observer = [&](std::string_view datagram, const rcss::Session& s) {
    const rcss::Message& m = watch.decode(datagram);
    if (m.kind == rcss::Message::Kind::SenseBody) kicks[m.time] = m.body.kick;
    if (m.kind != rcss::Message::Kind::See || s.world().pose().last_fix != s.world().step()) return;
    const rcss::Estimate& e = s.world().pose();
    estimates[m.time].push_back({e.x, e.y, e.body});
  };
  auto player = std::make_unique<PlayerThread>();
  player->start(session, options);

  // Run 200 cycles past kick-off (on past that until the ball is touched, at most 600).
  const Placement at{-20, 8, -30, -5, 0};
  Watch w;
  const bool answered = run_trainer(trainer, at, w, [](const Watch& x) {
    return (x.now >= x.kick_off + 200 && x.touched >= 0) || x.now > x.kick_off + 600;
  });
  player->finish();
  EXPECT_EQ(player->result.outcome, rcss::Outcome::Interrupted) << player->result.message;
  ASSERT_TRUE(answered) << "rcssserver went silent; log:\n" << live.server->log();
  ASSERT_GE(w.kick_off, 0) << "the player never appeared in see_global";

  Errors err;
  for (const auto& [time, poses] : estimates) {
    const auto t = w.truth.find(time);
    if (t == w.truth.end() || t->second.size() != 1 || poses.size() != 1) continue;  // stoppage time repeats
    const Pose& a = poses.front();
    const Pose& b = t->second.front();
    err.add(std::hypot(a.x - b.x, a.y - b.y), rcss::normalize_deg(a.body - b.body));
  }
  int kicked = 0;
  for (const auto& [time, k] : kicks)
    if (w.touched >= 0 && time <= w.touched) kicked = k;
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  std::printf(
      "[   live   ] %d trainer cycles, %.2f s; %d sees compared: mean %.3f m worst %.3f m "
      "(heading worst %.2f deg); ball first touched %d cycles after kick-off (%d kicks by then, "
      "ball %.2f m from the player)\n",
      w.cycles, seconds, err.n, err.mean(), err.worst, err.heading_worst,
      w.touched >= 0 ? w.touched - w.kick_off : -1, kicked, w.touch_distance);
  EXPECT_GT(err.n, 50);
  EXPECT_LT(err.mean(), 0.2);
  EXPECT_LT(err.worst, 0.5);
  EXPECT_LT(err.heading_worst, 2.0);
  ASSERT_GE(w.touched, 0) << "the player did not touch the ball within 600 cycles";
  EXPECT_LE(w.touched - w.kick_off, 200);
}

// The `agent` command itself, with the thesis's defaults (Random Turn): given a kickable ball
// it plays it at once, and when the trainer ends the game it says bye and exits 0.
TEST(Live, AgentCommandPlaysAndExitsAtTimeOver) {
  FS_REQUIRE_LIVE_SERVER(binary);
  Live live(binary);
  Trainer& trainer = *live.trainer;
  trainer.link.send(rcss::ear_command(true));
  trainer.link.send(rcss::eye_command(true));
  Child agent({FS_AGENT_BINARY, "--host", "127.0.0.1", "--port", std::to_string(live.server->port()),
               "--team", kTeam, "--ruleset", test_support::source_path("rulesets/thesis-robocup.rules"),
               "--log-level", "warn", "--timeout", "5"},
              environment_with("RCSS_CONF_DIR", live.server->dir().string()), live.server->dir(),
              "agent.log");

  const Placement at{-10, 0, 0, -9.4, 0};  // 0.6 m ahead: kickable (1.085 m)
  Watch w;
  const bool answered = run_trainer(trainer, at, w, [](const Watch& x) {
    return (x.touched >= 0 && x.now >= x.touched + 5) || x.now > x.kick_off + 50;
  });
  ASSERT_TRUE(answered) << "rcssserver went silent; log:\n" << live.server->log();
  trainer.link.send(rcss::change_mode_command("time_over"));
  trainer.link.send(rcss::done_command());
  for (const auto until = Clock::now() + 15s; Clock::now() < until && agent.running();)
    if (const rcss::Message* m = trainer.receive(50ms); m && m->kind == rcss::Message::Kind::Think)
      trainer.link.send(rcss::done_command());
  const std::optional<int> code = agent.wait(100ms);
  std::printf("[   live   ] agent touched the ball %d cycles after kick-off, exit code %d\n",
              w.touched >= 0 ? w.touched - w.kick_off : -1, code.value_or(-1));
  EXPECT_GE(w.touched, 0) << "agent log:\n" << agent.log();
  EXPECT_LE(w.touched - w.kick_off, 10);
  EXPECT_EQ(code, std::optional<int>(0)) << "agent log:\n" << agent.log();
}

}  // namespace
