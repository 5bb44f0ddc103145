// The online coach's one job here: before the first kick-off, put each of our players on a
// player type of the team's choosing. rcssserver hands a team's players types 0, 1, 2, ... in
// the order they joined, whatever those random types are worth; only an online coach may
// change them, freely until the first kick-off. The coach joins on the server's online-coach
// port, reads the types the server offers, asks for the changes, then says bye.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rcss/world.hpp"

namespace rcss {

struct CoachOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6002;  // rcssserver's olcoach_port
  std::string team;
  std::chrono::milliseconds timeout{2000};  // for the server's answers
};

// Uniform number and player type pairs, from the types offered (indexed by type id).
using TypeChoice = std::function<std::vector<std::pair<int, int>>(const std::vector<PlayerPhysics>& types)>;

struct CoachResult {
  bool ok = false;
  std::string message;  // what was changed, or why nothing was
};

CoachResult run_coach(const CoachOptions& options, const TypeChoice& choose);

}  // namespace rcss
