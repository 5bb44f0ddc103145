#pragma once
// Replays: every tick's positions and events, written as line-oriented text.
#include <array>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "simplesoccer/game.hpp"

namespace simplesoccer {

struct FramePlayer {
  Cell cell;
  double facing = 0.0;
};

struct Frame {
  int tick = 0;
  Cell ball;
  std::array<int, 2> score{};
  int kicker = -1;    // player whose kick took effect this tick, or -1
  int goal_for = -1;  // index(Side) of the team that scored this tick, or -1
  std::vector<FramePlayer> players;
};

struct Replay {
  int length = 0;
  int width = 0;
  int goal_width = 0;
  double centre_circle_radius = 0.0;
  std::vector<Side> teams;  // one per player
  std::vector<Frame> frames;
  std::string end_reason = "none";

  int centre_x() const { return (length - 1) / 2; }
  int centre_y() const { return (width - 1) / 2; }
};

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Captures a game: frame 0 at construction, then one frame per capture() after each tick.
class Recorder {
 public:
  explicit Recorder(const Game& game);
  void capture();
  // Call when the game is over; returns the finished replay.
  const Replay& finish();
  const Replay& replay() const { return replay_; }

 private:
  const Game& game_;
  Replay replay_;
};

void write_replay(std::ostream& out, const Replay& r);
void save_replay(const std::string& path, const Replay& r);
// Throws ReplayError naming the source and line for malformed input.
Replay read_replay(std::istream& in, const std::string& source);
Replay load_replay(const std::string& path);

// Plays one game with BallChaser players and records it.
Replay play_demo(const Config& config, int west_players, int east_players, std::uint64_t seed);

}  // namespace simplesoccer
