// Opponents on a pitch (issue 42's task, evaluation/opposition.hpp): helios-base's goalkeeper and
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

#include "evaluation/opposition.hpp"
#include "rcss/server.hpp"

namespace robocup {

inline constexpr const char* kOpponentTeam = "HELIOS_base";  // helios-base's own name

// helios-base's folder: `configured`, or $HELIOS when empty. Throws std::runtime_error with
// advice when it does not hold an executable sample_player, player.conf and formations-dt.
std::string helios_folder(const std::string& configured);

// One helios-base player, `role` ("goalkeeper", "defender 2", "attacker"), joining team `team`
// on the server of `port` (as its goalkeeper when `goalie`), run in `dir` with its output in
// helios-TEAM-N.log, where N counts the players started there.
class HeliosPlayer {
 public:
  HeliosPlayer(const std::string& folder, const std::string& team, bool goalie, std::string role,
               std::uint16_t port, const std::filesystem::path& dir);
  bool running() { return process_.running(); }
  pid_t pid() const { return process_.pid(); }
  std::string name() const;  // "helios-base's goalkeeper (pid P)"
  std::string log_tail(std::size_t bytes = 600) const;

 private:
  std::string role_;
  rcss::ChildProcess process_;
};

// Opponent `unum` of `s`: the goalkeeper for 1, else a defender.
std::unique_ptr<HeliosPlayer> start_opponent(const evaluation::Opposition& s, int unum, std::uint16_t port,
                                             const std::filesystem::path& dir);

}  // namespace robocup
