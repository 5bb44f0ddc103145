// The player's network loop: join the game, answer the server until the game ends, SIGINT
// (the stop flag) or silence, then say goodbye and wait until the server has stopped sending.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/session.hpp"

namespace rcss {

struct ClientOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  std::chrono::milliseconds init_timeout{3000};     // no answer to init within this: unreachable
  std::chrono::milliseconds silence_timeout{3000};  // no datagram within this: the server is gone
  // Called after the session has handled each datagram (tests watch the world model with it).
  std::function<void(std::string_view datagram, const Session& session)> observer;
  // run_team: called once every player has joined, before the game is served (a coach's turn).
  std::function<void()> joined;
};

enum class Outcome { GameOver, Interrupted, Unreachable, Refused, Silent };

struct ClientResult {
  Outcome outcome = Outcome::Unreachable;
  std::string message;
};

ClientResult run_client(Session& session, const ClientOptions& options, const std::atomic<bool>& stop);
// Players of one team on this thread: they join one after another, so that the server gives
// them uniform numbers in this order, then one poll serves them all until every one is out of
// the game. A result per player, in order.
std::vector<ClientResult> run_team(const std::vector<Session*>& team, const ClientOptions& options,
                                   const std::atomic<bool>& stop);
int exit_code(Outcome outcome);  // 0 for GameOver, 130 for Interrupted, 1 otherwise

}  // namespace rcss
