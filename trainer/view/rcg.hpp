// rcssserver's game log (.rcg), text versions 4 to 6 (rcssserver 19 writes 6): one line per
// record. The reader keeps what a viewer draws (every show: ball and players; play modes; team
// names and score) and skips the parameter records. It is bounded like the message reader: each
// line goes through the bounded s-expression reader, the file and the number of shows have
// limits, and a truncated or corrupt log is an error naming the file and line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace view {

struct LoggedPlayer {
  char side = 'l';  // 'l' or 'r'
  int unum = 0;
  double x = 0, y = 0, body = 0;  // metres, degrees (rcssserver's frame: y down, angles clockwise)
};

struct Show {
  int time = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  int mode = 0;                       // index into GameLog::modes
  int score_l = 0, score_r = 0;       // as of this show
  std::vector<LoggedPlayer> players;  // those on the field
};

struct GameLog {
  int version = 0;
  std::string team_l, team_r;
  std::vector<std::string> modes;  // distinct play mode names, in order of first appearance
  std::vector<Show> shows;
  // Every (playmode TIME MODE) record: a set play taken in the cycle it was called has no show.
  struct ModeChange {
    int time = 0, mode = 0;
  };
  std::vector<ModeChange> mode_changes;
};

inline constexpr std::size_t kMaxShows = 200000;  // a full match with extra time is about 6,000

// Throws std::runtime_error "SOURCE:LINE: ..." for anything that is not such a log.
GameLog parse_rcg(std::string_view text, const std::string& source);
GameLog load_rcg(const std::string& path);

}  // namespace view
