#include "rcss/client.hpp"

#include <spdlog/spdlog.h>

#include <vector>

#include "rcss/connection.hpp"

namespace rcss {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string where(const ClientOptions& o) { return o.host + ":" + std::to_string(o.port); }

void send_all(Connection& c, const std::vector<std::string>& out) {
  for (const std::string& s : out) c.send(s);
}

// Sends the hello until the server answers; false when it never does.
bool join(Connection& c, Session& s, const ClientOptions& o, const std::atomic<bool>& stop,
          std::vector<std::string>& out) {
  const auto deadline = Clock::now() + o.init_timeout;
  const auto retry = std::max<std::chrono::milliseconds>(o.init_timeout / 3, 1ms);
  while (Clock::now() < deadline && !stop) {
    c.send(s.hello());
    const auto reply = c.receive(retry);
    if (!reply) continue;
    s.handle(*reply, out);
    if (o.observer) o.observer(*reply, s);
    send_all(c, out);
    return true;
  }
  return false;
}

}  // namespace

int exit_code(Outcome outcome) {
  return outcome == Outcome::GameOver || outcome == Outcome::Interrupted ? 0 : 1;
}

ClientResult run_client(Session& session, const ClientOptions& o, const std::atomic<bool>& stop) {
  Connection c(o.host, o.port);
  std::vector<std::string> out;
  if (!join(c, session, o, stop, out)) {
    if (stop) return {Outcome::Interrupted, "interrupted before the server answered"};
    return {Outcome::Unreachable, "no answer from rcssserver at " + where(o) + " within " +
                                      std::to_string(o.init_timeout.count()) + " ms"};
  }
  if (session.refused()) return {Outcome::Refused, "rcssserver refused the player: " + *session.refused()};
  spdlog::debug("server answered from port {}", c.peer_port());
  auto last = Clock::now();
  while (!session.finished()) {
    if (stop) {
      c.send(session.goodbye());
      return {Outcome::Interrupted, "interrupted: said bye"};
    }
    const auto msg = c.receive(100ms);
    if (!msg) {
      if (Clock::now() - last > o.silence_timeout)
        return {Outcome::Silent, "rcssserver at " + where(o) + " went silent for " +
                                     std::to_string(o.silence_timeout.count()) + " ms"};
      continue;
    }
    last = Clock::now();
    session.handle(*msg, out);
    if (o.observer) o.observer(*msg, session);
    send_all(c, out);
    if (session.refused()) return {Outcome::Refused, "rcssserver refused the player: " + *session.refused()};
  }
  return {Outcome::GameOver, "game over"};
}

}  // namespace rcss
