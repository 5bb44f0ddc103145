// rcssserver's game log (.rcg), text versions 4 to 6 (rcssserver 19 writes 6): one line per
// record. The reader keeps what a viewer draws (every show: ball and players; play modes; team
// names and score) and skips the parameter records. It is bounded like the message reader: each
// line goes through the bounded s-expression reader, the file and the number of shows have
// limits, and a truncated or corrupt log is an error naming the file and line. A gzip-compressed
// log (.rcg.gz, rcssserver's server::game_log_compression) is read too, known by its magic bytes
// whatever its name, and bounded as well: its text no longer than a plain file may be, and a
// truncated or corrupt gzip stream is an error naming the file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "brain/text_io.hpp"

namespace view {

struct LoggedPlayer {
  char side = 'l';  // 'l' or 'r'
  int unum = 0;
  double x = 0, y = 0, body = 0;  // metres, degrees (rcssserver's frame: y down, angles clockwise)
  double neck = 0;                // degrees off the body
  double view = 0;                // the view cone's width in degrees, 0 where the log gives none
  unsigned long state = 0;        // rcssserver's flags of the cycle: kLoggedKick, kLoggedTackle, ...
  friend bool operator==(const LoggedPlayer&, const LoggedPlayer&) = default;
};

inline constexpr double kLoggedBallDecay = 0.94;  // rcssserver's default ball_decay

// rcssserver's player state flags: a kick sent in the cycle (with kLoggedKickFault, the ball was
// out of reach), a goalie's catch, and a tackle (kept for the tackle_cycles the player is held
// after it).
inline constexpr unsigned long kLoggedKick = 0x2, kLoggedKickFault = 0x4, kLoggedCatch = 0x10,
                               kLoggedCatchFault = 0x20, kLoggedTackle = 0x1000, kLoggedTackleFault = 0x2000,
                               kLoggedYellowCard = 0x40000, kLoggedRedCard = 0x80000;

struct Show {
  int time = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  int mode = 0;                       // index into GameLog::modes
  int score_l = 0, score_r = 0;       // as of this show
  std::vector<LoggedPlayer> players;  // those on the field
  friend bool operator==(const Show&, const Show&) = default;
};

// Whether `p`, as the show `after` the cycle logs it, played the ball in that cycle: its kick, its
// catch, or a tackle new since `before` (the show of the cycle before).
bool played_ball(const LoggedPlayer& p, const Show& before);

struct GameLog {
  int version = 0;
  std::string team_l, team_r;
  std::vector<std::string> modes;  // distinct play mode names, in order of first appearance
  std::vector<Show> shows;
  // Every (playmode TIME MODE) record: a set play taken in the cycle it was called has no show.
  struct ModeChange {
    int time = 0, mode = 0;
    friend bool operator==(const ModeChange&, const ModeChange&) = default;
  };
  std::vector<ModeChange> mode_changes;
  friend bool operator==(const GameLog&, const GameLog&) = default;
};

inline constexpr std::size_t kMaxShows = 200000;  // a full match with extra time is about 6,000

// Throws std::runtime_error "SOURCE:LINE: ..." for anything that is not such a log. `text` may be
// the gzip-compressed log (it starts with the bytes 1f 8b), which is then decompressed first.
GameLog parse_rcg(std::string_view text, const std::string& source);
GameLog load_rcg(const std::string& path);

// gzip's magic bytes, 1f 8b, at the start of `data`.
bool is_gzip(std::string_view data);
// `data` (one or more gzip members) decompressed, at most `max_bytes` of it. Throws
// std::runtime_error "SOURCE: ..." for a truncated or corrupt stream or one that decompresses to
// more than `max_bytes` (a gzip bomb).
std::string gunzip(std::string_view data, const std::string& source, std::size_t max_bytes);
// A log file's text (a game log, the .rcl text log): its bytes, or gunzipped when they are gzip;
// the file and its text at most `max_bytes`, as any text file.
std::string read_log_text(const std::string& path, std::string_view what,
                          std::size_t max_bytes = brain::kMaxTextFileBytes);

}  // namespace view
