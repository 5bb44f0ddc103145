// A self-contained HTML page that plays back a game log (view/rcg.hpp) in the browser: the
// field to scale, both teams with body directions, the ball, score, play mode and cycle; play,
// pause, speed, a cycle slider and keyboard steps (arrows, Shift for 10, space). With the
// per-cycle log that `trainer play --env robocup --log-dir` writes (cycles.csv) it also shows
// our player's own position estimate beside the true one, its percept, the rule that fired with
// its support (or the skill that acted) and the command sent. Positions are kept to the
// centimetre. `#cycle=N` in the page's address opens it paused at cycle N.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "view/rcg.hpp"

namespace view {

// One row of cycles.csv: what our player (left, number 1) knew and did at one cycle.
struct PlayerCycle {
  int cycle = 0;
  double estimated_x = 0, estimated_y = 0;
  bool ball_seen = false, goal_seen = false;
  double ball_distance = 0, ball_direction = 0, goal_distance = 0, goal_direction = 0;
  std::string source, action, commands;  // source: rule, queued, goto_ball, default or idle
  int rule = 0;                          // from 1, when source is rule
  double support = 0;
};

// Reads cycles.csv; errors name the file, line and column.
std::vector<PlayerCycle> load_cycles(const std::filesystem::path& path);

std::string game_page(const GameLog& log, const std::vector<PlayerCycle>& cycles, const std::string& title);

}  // namespace view
