// The player's network loop: join the game, answer the server until the game ends, SIGINT
// (the stop flag) or silence, then say goodbye.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "rcss/session.hpp"

namespace rcss {

struct ClientOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  std::chrono::milliseconds init_timeout{3000};     // no answer to init within this: unreachable
  std::chrono::milliseconds silence_timeout{3000};  // no datagram within this: the server is gone
  // Called after the session has handled each datagram (tests watch the world model with it).
  std::function<void(std::string_view datagram, const Session& session)> observer;
};

enum class Outcome { GameOver, Interrupted, Unreachable, Refused, Silent };

struct ClientResult {
  Outcome outcome = Outcome::Unreachable;
  std::string message;
};

ClientResult run_client(Session& session, const ClientOptions& options, const std::atomic<bool>& stop);
int exit_code(Outcome outcome);  // 0 for GameOver and Interrupted, 1 otherwise

}  // namespace rcss
