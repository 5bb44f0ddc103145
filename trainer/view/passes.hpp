// The passes a team said as it played them (librcsc's pass part, which our agent and helios-base
// say with the kick), set against what the ball did: the speed the kick gave against the speed
// said, who touched the ball next, and whether the other side took it before the ball had rolled
// to the receive point. Read from a match's game log and its text log (rcssserver's .rcl, where
// every say is logged as the server received it).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "view/rcg.hpp"

namespace view {

inline constexpr std::array<double, 4> kPassSpeedBands = {1.3, 1.7, 2.1, 2.5};  // m a cycle: band edges

struct PassBand {
  int said = 0;
  double given = 0;  // the sum of the speeds the kicks gave (divide by said)
  int taken = 0;     // the other side's touch next
};

struct PassAudit {
  int said = 0;  // in play on, one passer of the side in the cycle, the next show in the log
  int to_receiver = 0, to_passer = 0, to_mate = 0, to_opponent = 0, untouched = 0;  // who touched it next
  int taken_on_way = 0;  // of to_opponent: before the ball had rolled as far as the receive point
  // of to_opponent: the cycles before the kick that the player who took it was last inside the
  // passer's view cone (within 40 m, or 3 m whatever the head faced): 0-1, 2-10, 11-30, not in 30
  std::array<int, 4> taker_in_view{};
  std::array<PassBand, kPassSpeedBands.size() + 1> by_speed{};  // by the speed said
  // the receiver's distance from the receive point at the kick, and when the ball had rolled
  // there (metres; passes whose receiver the log shows then)
  std::vector<double> receiver_at_kick, receiver_at_meeting;
};

// Both sides' passes (left, right). `rcl` is the text log's content; `source` names it in errors.
std::array<PassAudit, 2> audit_passes(const GameLog& log, std::string_view rcl, const std::string& source);
std::string passes_text(const GameLog& log, const std::array<PassAudit, 2>& audit);

}  // namespace view
