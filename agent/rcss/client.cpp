#include "rcss/client.hpp"

#include <spdlog/spdlog.h>

#include <poll.h>

#include <memory>
#include <span>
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

// After (bye) the server may still be sending: the rest of the cycle, and in synch mode a
// (think) every cycle until it exits (100 cycles after time over, a few seconds). Keep the
// socket open until it has been quiet for a moment, so that it never writes to a closed port;
// but no longer than `most` (after Ctrl-C, or when a trainer keeps the server going).
constexpr auto kDrainAfterGame = 10s, kDrainAfterStop = 1s;

void drain(std::span<Connection* const> connections, std::chrono::seconds most) {
  std::vector<pollfd> fds;
  for (Connection* c : connections) fds.push_back({c->native_handle(), POLLIN, 0});
  for (const auto deadline = Clock::now() + most; Clock::now() < deadline;) {
    if (::poll(fds.data(), fds.size(), 200) <= 0) break;  // quiet for 200 ms (or a signal)
    for (Connection* c : connections)
      while (c->try_receive()) {
      }
  }
}

ClientResult refused(const Session& s) {
  return {Outcome::Refused, "rcssserver refused the player: " + *s.refused()};
}

ClientResult unreachable(const ClientOptions& o) {
  return {Outcome::Unreachable, "no answer from rcssserver at " + where(o) + " within " +
                                    std::to_string(o.init_timeout.count()) + " ms"};
}

ClientResult silent(const ClientOptions& o) {
  return {Outcome::Silent, "rcssserver at " + where(o) + " went silent for " +
                               std::to_string(o.silence_timeout.count()) + " ms"};
}

}  // namespace

int exit_code(Outcome outcome) {
  if (outcome == Outcome::Interrupted) return 130;  // as every command stopped by Ctrl-C or SIGTERM
  return outcome == Outcome::GameOver ? 0 : 1;
}

ClientResult run_client(Session& session, const ClientOptions& o, const std::atomic<bool>& stop) {
  Connection c(o.host, o.port);
  std::vector<std::string> out;
  if (!join(c, session, o, stop, out)) {
    if (stop) return {Outcome::Interrupted, "interrupted before the server answered"};
    return unreachable(o);
  }
  if (session.refused()) return refused(session);
  spdlog::debug("server answered from port {}", c.peer_port());
  auto last = Clock::now();
  Connection* const connection[] = {&c};
  while (!session.finished()) {
    if (stop) {
      c.send(session.goodbye());
      drain(connection, kDrainAfterStop);
      return {Outcome::Interrupted, "interrupted: said bye"};
    }
    const auto msg = c.receive(100ms);
    if (!msg) {
      if (Clock::now() - last > o.silence_timeout) return silent(o);
      continue;
    }
    last = Clock::now();
    session.handle(*msg, out);
    if (o.observer) o.observer(*msg, session);
    send_all(c, out);
    if (session.refused()) return refused(session);
  }
  drain(connection, kDrainAfterGame);
  return {Outcome::GameOver, "game over"};
}

std::vector<ClientResult> run_team(const std::vector<Session*>& team, const ClientOptions& o,
                                   const std::atomic<bool>& stop) {
  struct Link {
    Session* session;
    std::unique_ptr<Connection> c;
    Clock::time_point last;
    std::optional<ClientResult> result;  // set when this player is out of the game
  };
  std::vector<Link> links;
  std::vector<std::string> out;
  bool unanswered = false;   // a server that did not answer one player is not tried again
  for (Session* s : team) {  // one at a time: the server numbers players in the order they join
    Link& l = links.emplace_back(Link{s, std::make_unique<Connection>(o.host, o.port), Clock::now(), {}});
    if (stop)
      l.result = {Outcome::Interrupted, "interrupted before joining"};
    else if (unanswered || !join(*l.c, *s, o, stop, out)) {
      l.result = unreachable(o);
      unanswered = true;
    } else if (s->refused())
      l.result = refused(*s);
    l.last = Clock::now();
  }
  if (o.joined && !stop) {
    o.joined();
    for (Link& l : links) l.last = Clock::now();
  }
  std::vector<pollfd> fds;
  std::vector<Link*> polled;
  for (;;) {
    fds.clear();
    polled.clear();
    for (Link& l : links)
      if (!l.result) {
        fds.push_back({l.c->native_handle(), POLLIN, 0});
        polled.push_back(&l);
      }
    if (polled.empty()) break;
    if (stop) {
      for (Link* l : polled) {
        l->c->send(l->session->goodbye());
        l->result = {Outcome::Interrupted, "interrupted: said bye"};
      }
      break;
    }
    if (::poll(fds.data(), fds.size(), 100) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
    const auto now = Clock::now();
    for (std::size_t i = 0; i < polled.size(); ++i) {
      Link& l = *polled[i];
      if (fds[i].revents & (POLLIN | POLLERR)) l.last = now;
      while (fds[i].revents && !l.result) {  // everything that has arrived for this player
        const auto msg = l.c->try_receive();
        if (!msg) break;
        l.session->handle(*msg, out);
        if (o.observer) o.observer(*msg, *l.session);
        send_all(*l.c, out);
        if (l.session->refused())
          l.result = refused(*l.session);
        else if (l.session->finished())
          l.result = {Outcome::GameOver, "game over"};
      }
      if (!l.result && now - l.last > o.silence_timeout) l.result = silent(o);
    }
  }
  std::vector<Connection*> connections;  // the clean end of every link at once
  for (Link& l : links) connections.push_back(l.c.get());
  drain(connections, stop ? kDrainAfterStop : kDrainAfterGame);
  std::vector<ClientResult> results;
  for (Link& l : links) results.push_back(*l.result);
  return results;
}

}  // namespace rcss
