// What happened in a match, from its game log (.rcg): the score, each side's kicks, possessions,
// shots (by distance, and how many went in) and goalie catches, who touched the ball after its kicks
// in its own half, its passes in play and how many a teammate played next, how long each side
// had the ball and how long it was in each half, and every
// set play with the cycles it took to be taken, who touched the ball after it and whether a goal followed
// before the next set play
// (`trainer view GAME.rcg --summary`, which also reads the .rcl text log beside it).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "view/passes.hpp"
#include "view/rcg.hpp"

namespace view {

struct SidePlay {
  int goals = 0;
  int kicks = 0;        // the ball's velocity changed beside one of this side's players
  int possessions = 0;  // runs of this side's kicks that the other side's kicks end
  int shots = 0;        // kicks that send the ball toward the opponents' goal mouth and reach its line
  int catches = 0;      // goalie_catch_ball calls
  // The shots by the kick's distance from the goal's centre (kShotRanges), and how many of
  // them this side's next goal followed before anyone kicked the ball again.
  std::array<int, 3> shots_from{}, scored_from{};
  // Kicks in play on with the ball in this side's own half that another kick followed before any
  // referee call, and how many of those next kicks were this side's: how well it keeps the ball.
  int own_half_kicks = 0, own_half_kept = 0;
  // Kicks in play on whose next kick, before any referee call, was another player's: passes, and
  // those a teammate played next (a dribble, the same player again, is neither).
  int passes = 0, passes_completed = 0;
  // The same passes by the third of the pitch the kick was made in (this side's own, the middle,
  // the other side's), and those the other side played next: where the ball is lost.
  std::array<int, 3> passes_from{}, passes_lost_from{};
  // The same passes by the kicker's uniform number (index 1-11), and those the other side
  // played next: which players lose the ball.
  std::array<int, 12> passes_by{}, passes_lost_by{};
  // kicks in play, and of them those another player's kick, tackle or catch met in the same cycle (the
  // server adds the kicks up): a teammate's, an opponent's
  int kicks_in_play = 0, kicks_with_mate = 0, kicks_with_opponent = 0;
  int held = 0;  // play_on cycles after this side's kick, before any other kick or call
  // Fouls the referee called against this side (foul_charge, foul_push), and its players shown
  // a yellow or a red card (the flags of the game log's shows).
  int fouls = 0, yellow_cards = 0, red_cards = 0;
};

inline constexpr double kPitchHalfLength = 52.5;
// The x (in a side's own coordinates, its goal at -kPitchHalfLength) where the middle third of
// the pitch begins; it ends at the mirror image.
inline constexpr double kThirdEdge = -kPitchHalfLength / 3;

// The upper ends of the first two distance bands of SidePlay::shots_from, metres.
inline constexpr std::array<double, 2> kShotRanges{16, 25};

struct SetPlay {
  std::string mode;  // the referee's call, e.g. "kick_in_l"
  char taker = 'l';  // the side that takes it
  int start = 0, cycles = 0;
  bool dropped = false;  // not taken in time: the referee dropped the ball
  // Before the next set play: the side of the first kick after the set play's own (0: none),
  // and the side that scored (0: no goal).
  char next_touch = 0;
  char goal = 0;
};

struct MatchSummary {
  std::string team_l, team_r;
  int cycles = 0;
  std::array<SidePlay, 2> side;                 // left, right
  int ball_left_half = 0, ball_right_half = 0;  // play_on cycles with the ball on each side of x = 0
  std::vector<SetPlay> set_plays;
  // Contests: kicks in play that an opponent's kick, tackle or catch met in the same cycle (the
  // ball goes neither's way) with a kick after before any referee call, and of those the side
  // whose kick came next (left, right).
  int contests = 0;
  std::array<int, 2> contests_next{};
  std::array<PassAudit, 2> passes{};  // the passes each side said, when the text log was read
};

// A referee call as the server's text log (.rcl) has it: "TIME,STEP\t(referee MODE)".
struct RefereeRecord {
  int time = 0;
  std::string mode;
  friend bool operator==(const RefereeRecord&, const RefereeRecord&) = default;
};
// The referee calls of an .rcl; other lines are skipped. Throws "SOURCE:LINE: ..." for a
// referee line it cannot read.
std::vector<RefereeRecord> parse_rcl_referee(std::string_view text, const std::string& source);
// The same from the file, plain or gzip-compressed (read_log_text).
std::vector<RefereeRecord> load_rcl_referee(const std::string& path);
// The text log beside game log `game`: GAME.rcl or GAME.rcl.gz for GAME.rcg or GAME.rcg.gz (the
// one compressed as the game log is, first); empty when there is none.
std::string text_log_beside(const std::string& game);

// Set plays and catches come from `calls` when given (the .rcl has every call; the .rcg only
// the modes that last into a new cycle), else from the game log's playmode records.
MatchSummary summarise(const GameLog& log, const std::vector<RefereeRecord>* calls = nullptr);
std::string summary_text(const MatchSummary& m);

}  // namespace view
