// Opponents on a pitch (issue 42, as Half Field Offense has them): helios-base's goalkeeper and
// 0 to N of its defenders, each a sample_player process beside the pitch's server, on the right.
// They join one at a time, because rcssserver numbers a team's players in the order they join:
// the goalkeeper first (number 1), then the defenders as 2, 3, ... (helios-base's centre backs,
// then its side backs). Each process is a ChildProcess, so nothing outlives the trainer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rcss/server.hpp"

namespace robocup {

struct OpponentSettings {
  std::string helios;              // helios-base's folder (tools/build-helios); empty: $HELIOS
  int defenders = -1;              // -1: no opponents at all; else a goalkeeper and this many defenders
  int hold_cycles = 10;            // an opponent with the ball this many cycles in a row wins it
  std::string team = "HELIOS_base";
  int count() const { return defenders < 0 ? 0 : defenders + 1; }
};

// helios-base's folder: `configured`, or $HELIOS when empty. Throws std::runtime_error with
// advice when it does not hold an executable sample_player, player.conf and formations-dt.
std::string helios_folder(const std::string& configured);

// One helios-base player of the opponents, uniform number `unum` (1 is the goalkeeper), joining
// the server on `port`, run in `dir` with its output in opponent-N.log.
class Opponent {
 public:
  Opponent(const OpponentSettings& s, const std::string& folder, int unum, std::uint16_t port,
           const std::filesystem::path& dir);
  int unum() const { return unum_; }
  bool running() { return process_.running(); }
  pid_t pid() const { return process_.pid(); }
  std::string name() const;              // "helios-base's goalkeeper (pid P)"
  std::string log_tail(std::size_t bytes = 600) const;

 private:
  int unum_;
  rcss::ChildProcess process_;
};

}  // namespace robocup
