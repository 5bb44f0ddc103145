// What a game log (.rcg) says before the first kick-off: the player types on offer and the first
// show, where each player's type can be read.
#pragma once

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "rcss/messages.hpp"
#include "rcss/world.hpp"

namespace test_support {

struct GameLogStart {
  std::vector<rcss::PlayerPhysics> types;  // by type id
  std::string first_show;                  // the log's (show 1 ...) line, or ""
};

inline GameLogStart read_game_log_start(const std::string& text) {
  GameLogStart start;
  rcss::Decoder decoder;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("(player_type ", 0) == 0) {
      const rcss::Message& type = decoder.decode(line);
      if (type.kind != rcss::Message::Kind::PlayerType || type.unum < 0) continue;
      start.types.resize(std::max(start.types.size(), static_cast<std::size_t>(type.unum) + 1));
      start.types[static_cast<std::size_t>(type.unum)] = rcss::read_physics(type);
    } else if (line.rfind("(show 1 ", 0) == 0) {
      start.first_show = line;
    }
  }
  return start;
}

}  // namespace test_support
