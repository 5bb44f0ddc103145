#include "view/match.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "brain/text_io.hpp"

namespace view {
namespace {

constexpr double kKickJump = 0.3;     // m/cycle: a velocity change no decay explains
constexpr double kKickerReach = 2.0;  // metres: a kicker stands this near the ball
constexpr double kGoalHalfWidth = 7.01;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The side that takes the set play the referee called with `mode`, or 0 when it is none.
char set_play_taker(const std::string& mode) {
  if (mode.size() < 3 || mode[mode.size() - 2] != '_') return 0;
  const char side = mode.back();
  if (side != 'l' && side != 'r') return 0;
  for (const char* kind :
       {"kick_off", "kick_in", "free_kick", "indirect_free_kick", "corner_kick", "goal_kick"})
    if (mode == std::string(kind) + "_" + side) return side;
  // after an offence the named side is the offender and the other side kicks
  for (const char* kind :
       {"offside", "foul_charge", "foul_push", "back_pass", "free_kick_fault", "catch_fault"})
    if (mode == std::string(kind) + "_" + side) return side == 'l' ? 'r' : 'l';
  return 0;
}

// The side that scored, for a goal call ("goal_l" in the .rcg, "goal_l_3" in the .rcl), else 0.
char scorer(const std::string& mode) {
  return starts_with(mode, "goal_l") || starts_with(mode, "goal_r") ? mode[5] : 0;
}

// Does a ball at (x, y) with velocity (vx, vy) roll over the goal line of the side attacked by
// `kicker` between the posts (with a metre to spare)?
bool on_goal(char kicker, double x, double y, double vx, double vy) {
  const double line = kicker == 'l' ? kPitchHalfLength : -kPitchHalfLength;
  if ((line - x) * vx <= 0) return false;
  const double t = (line - x) / vx;  // in units of the velocity
  const double reach = std::hypot(vx, vy) / (1 - kLoggedBallDecay);
  if (std::hypot(line - x, t * vy) > reach) return false;
  return std::abs(y + t * vy) < kGoalHalfWidth + 1;
}

struct Kick {
  int time = 0;
  char side = 0;
  int unum = 0;
};

// The players shown a card at any time of the match: a card's flag stays in every show after it.
void count_cards(MatchSummary& m, const GameLog& log) {
  std::array<unsigned long, 24> flags{};  // by side and number
  for (const Show& s : log.shows)
    for (const LoggedPlayer& p : s.players)
      if (p.unum >= 1 && p.unum <= 11)
        flags[static_cast<std::size_t>((p.side == 'l' ? 0 : 12) + p.unum)] |= p.state;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    SidePlay& side = m.side[i < 12 ? 0 : 1];
    side.red_cards += (flags[i] & kLoggedRedCard) ? 1 : 0;
    side.yellow_cards += (flags[i] & kLoggedYellowCard) && !(flags[i] & kLoggedRedCard) ? 1 : 0;
  }
}

// The player nearest the ball in `s`, if within kKickerReach: its side and number, else side 0.
Kick kicker_in(const Show& s) {
  double best = kKickerReach;
  Kick k{s.time, 0, 0};
  for (const LoggedPlayer& p : s.players) {
    const double d = std::hypot(p.x - s.ball_x, p.y - s.ball_y);
    if (d < best) {
      best = d;
      k.side = p.side;
      k.unum = p.unum;
    }
  }
  return k;
}

// A kick in play, and whether another player kicked or tackled the ball in the same cycle;
// true when one of the other side did.
bool count_shared(SidePlay& p, const Show& before, const Show& after, const Kick& kicker) {
  ++p.kicks_in_play;
  bool mate = false, opponent = false;
  for (const LoggedPlayer& o : after.players) {
    if ((o.side == kicker.side && o.unum == kicker.unum) || !played_ball(o, before)) continue;
    (o.side == kicker.side ? mate : opponent) = true;
  }
  p.kicks_with_mate += mate;
  p.kicks_with_opponent += opponent;
  return opponent;
}

// The side of the first kick after each set play's own, before the next set play (kicks in
// time order).
void follow_set_plays(MatchSummary& m, const std::vector<std::pair<int, char>>& kicks) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < m.set_plays.size(); ++i) {
    SetPlay& s = m.set_plays[i];
    const int until = i + 1 < m.set_plays.size() ? m.set_plays[i + 1].start : std::numeric_limits<int>::max();
    while (k < kicks.size() && kicks[k].first <= s.start) ++k;
    if (k + 1 < kicks.size() && kicks[k + 1].first <= until) s.next_touch = kicks[k + 1].second;
  }
}

// Which of the shots went in: a goal of the shooting side called before the next kick.
struct Shot {
  int time;
  char side;
  std::size_t band;  // index into SidePlay::shots_from
};
void score_shots(MatchSummary& m, const std::vector<Shot>& shots,
                 const std::vector<std::pair<int, char>>& kicks, const std::vector<RefereeRecord>& calls) {
  for (const Shot& s : shots) {
    const auto next = std::upper_bound(kicks.begin(), kicks.end(), std::make_pair(s.time, '\x7f'));
    const int until = next == kicks.end() ? std::numeric_limits<int>::max() : next->first;
    const bool in = std::any_of(calls.begin(), calls.end(), [&](const RefereeRecord& c) {
      return scorer(c.mode) == s.side && c.time >= s.time && c.time <= until;
    });
    SidePlay& p = m.side[s.side == 'l' ? 0 : 1];
    ++p.shots_from[s.band];
    if (in) ++p.scored_from[s.band];
  }
}

// Of each kick in play (`in_play[k]`) whose next kick came before any referee call: whether that
// next kick was its side's, for kicks in the side's own half (`own_half[k]`) and contests
// (`contested[k]`), and for passes, the kicks that the next one was another player's, by the
// third they were made in (`third[k]`).
void follow_kicks(MatchSummary& m, const std::vector<Kick>& kicks, const std::vector<bool>& in_play,
                  const std::vector<bool>& own_half, const std::vector<bool>& contested,
                  const std::vector<int>& third, const std::vector<RefereeRecord>& calls) {
  std::size_t c = 0;
  for (std::size_t k = 0; k + 1 < kicks.size(); ++k) {
    const Kick &from = kicks[k], &to = kicks[k + 1];
    while (c < calls.size() && calls[c].time <= from.time) ++c;
    bool stopped = false;  // the ball went out, a foul, a goal, ... before the next kick
    for (std::size_t i = c; i < calls.size() && calls[i].time <= to.time && !stopped; ++i)
      stopped = calls[i].mode != "play_on";
    if (!in_play[k] || stopped) continue;
    if (contested[k]) {
      ++m.contests;
      ++m.contests_next[to.side == 'l' ? 0 : 1];
    }
    SidePlay& p = m.side[from.side == 'l' ? 0 : 1];
    if (own_half[k]) {
      ++p.own_half_kicks;
      if (to.side == from.side) ++p.own_half_kept;
    }
    if (to.side != from.side || to.unum != from.unum) {  // not a dribble
      const std::size_t by = std::min(static_cast<std::size_t>(from.unum), p.passes_by.size() - 1);
      ++p.passes;
      ++p.passes_from[static_cast<std::size_t>(third[k])];
      ++p.passes_by[by];
      if (to.side == from.side) {
        ++p.passes_completed;
      } else {
        ++p.passes_lost_from[static_cast<std::size_t>(third[k])];
        ++p.passes_lost_by[by];
      }
    }
  }
}

}  // namespace

std::vector<RefereeRecord> parse_rcl_referee(std::string_view text, const std::string& source) {
  // Every line of an rcssserver text log is TIME,STEP<tab>RECORD, its times in order; anything
  // else (random bytes, a file of another kind) is refused rather than trusted for set plays.
  constexpr int kMaxTime = 10'000'000;
  std::vector<RefereeRecord> calls;
  int line = 0, last = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
  };
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view l = text.substr(at, end - at);
    at = end + 1;
    ++line;
    if (l.empty()) continue;
    int time = 0, step = 0;
    const auto [p, ec] = std::from_chars(l.data(), l.data() + l.size(), time);
    const char* const stop = l.data() + l.size();
    const auto [q, ec2] = ec == std::errc{} && p < stop && *p == ','
                              ? std::from_chars(p + 1, stop, step)
                              : std::from_chars_result{p, std::errc::invalid_argument};
    if (ec != std::errc{} || ec2 != std::errc{} || q >= stop || *q != '\t')
      fail("not a text-log line (TIME,STEP<tab>RECORD)");
    if (time < 0 || time > kMaxTime || step < 0) fail("time " + std::to_string(time) + " out of range");
    // rcssserver stamps its half-time call with the next cycle and then logs the commands that
    // clients sent in the cycle just ended: a line may be one cycle behind the latest
    if (time < last - 1)
      fail("time " + std::to_string(time) + " before the line above's " + std::to_string(last));
    last = std::max(last, time);
    const std::string_view record = l.substr(static_cast<std::size_t>(q + 1 - l.data()));
    if (!record.starts_with("(referee ")) continue;
    const std::string_view mode = record.substr(9, record.size() >= 10 ? record.size() - 10 : 0);
    if (record.back() != ')' || mode.empty() || mode.size() > 40 ||
        mode.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string_view::npos)
      fail("a referee line that is not TIME,STEP\t(referee MODE)");
    if (calls.size() >= kMaxShows) fail("more than " + std::to_string(kMaxShows) + " referee calls");
    calls.push_back({time, std::string(mode)});
  }
  return calls;
}

std::vector<RefereeRecord> load_rcl_referee(const std::string& path) {
  return parse_rcl_referee(read_log_text(path, "text log"), path);
}

std::string text_log_beside(const std::string& game) {
  std::filesystem::path rcl(game);
  const bool gz = rcl.extension() == ".gz";
  if (gz) rcl.replace_extension();  // GAME.rcg.gz -> GAME.rcg
  const std::string plain = rcl.replace_extension(".rcl").string(), compressed = plain + ".gz";
  for (const std::string& candidate : {gz ? compressed : plain, gz ? plain : compressed}) {
    std::error_code ec;
    if (std::filesystem::exists(candidate, ec)) return candidate;
  }
  return {};
}

MatchSummary summarise(const GameLog& log, const std::vector<RefereeRecord>* given) {
  MatchSummary m;
  m.team_l = log.team_l;
  m.team_r = log.team_r;
  if (log.shows.empty()) return m;
  const Show& last = log.shows.back();
  m.cycles = last.time;
  m.side[0].goals = last.score_l;
  m.side[1].goals = last.score_r;
  std::vector<RefereeRecord> from_log;
  if (!given)
    for (const GameLog::ModeChange& c : log.mode_changes)
      from_log.push_back({c.time, log.modes[static_cast<std::size_t>(c.mode)]});
  const std::vector<RefereeRecord>& calls = given ? *given : from_log;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    const std::string& name = calls[i].mode;
    if (starts_with(name, "goalie_catch_ball_")) ++m.side[name.back() == 'l' ? 0 : 1].catches;
    if (starts_with(name, "foul_charge_") || starts_with(name, "foul_push_"))
      ++m.side[name.back() == 'l' ? 0 : 1].fouls;
    // a goal follows the set play called last (by order: the clock stops while a goal is called)
    if (scorer(name) && !m.set_plays.empty() && !m.set_plays.back().goal)
      m.set_plays.back().goal = scorer(name);
    const char taker = set_play_taker(name);
    if (!taker) continue;
    const bool next = i + 1 < calls.size();
    const int end = next ? calls[i + 1].time : m.cycles;
    m.set_plays.push_back(
        {name, taker, calls[i].time, end - calls[i].time, next && calls[i + 1].mode == "drop_ball"});
  }
  char last_kicker = 0;
  char holder = 0;                          // the side that kicked last in this run of play on
  std::vector<std::pair<int, char>> kicks;  // cycle, kicking side
  std::vector<Kick> kickers;                // the same with the kicker's number
  std::vector<bool> in_play, own_half;      // of each kick: made in play on (in its side's own half)
  std::vector<bool> contested;              // and met by an opponent's touch in the same cycle
  std::vector<int> third;                   // and the third of the pitch, 0 its side's own
  std::vector<Shot> shots;
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const Show& s = log.shows[i];
    const std::string& name = log.modes[static_cast<std::size_t>(s.mode)];
    if (name == "play_on") {
      (s.ball_x < 0 ? m.ball_left_half : m.ball_right_half) += 1;
      if (holder) ++m.side[holder == 'l' ? 0 : 1].held;
    } else {
      holder = 0;
    }
    if (i == 0 || log.shows[i - 1].time + 1 != s.time) continue;  // one step apart
    const Show& before = log.shows[i - 1];
    const double dvx = s.ball_vx - kLoggedBallDecay * before.ball_vx,
                 dvy = s.ball_vy - kLoggedBallDecay * before.ball_vy;
    if (std::hypot(dvx, dvy) < kKickJump) continue;
    const Kick kicker = kicker_in(before);
    const char side = kicker.side;
    if (side == 0) continue;
    SidePlay& p = m.side[side == 'l' ? 0 : 1];
    ++p.kicks;
    kicks.emplace_back(s.time, side);
    kickers.push_back({s.time, side, kicker.unum});
    in_play.push_back(log.modes[static_cast<std::size_t>(before.mode)] == "play_on");
    contested.push_back(in_play.back() && count_shared(p, before, s, kicker));
    own_half.push_back(in_play.back() && (side == 'l' ? before.ball_x < 0 : before.ball_x > 0));
    const double x = side == 'l' ? before.ball_x : -before.ball_x;  // in the kicker's coordinates
    third.push_back(x < kThirdEdge ? 0 : x < -kThirdEdge ? 1 : 2);
    if (side != last_kicker) ++p.possessions;
    last_kicker = holder = side;
    if (on_goal(side, s.ball_x, s.ball_y, s.ball_vx, s.ball_vy)) {
      ++p.shots;
      const double goal_x = side == 'l' ? kPitchHalfLength : -kPitchHalfLength;
      const double d = std::hypot(goal_x - before.ball_x, before.ball_y);
      shots.push_back({s.time, side, d < kShotRanges[0] ? 0u : d < kShotRanges[1] ? 1u : 2u});
    }
  }
  count_cards(m, log);
  follow_set_plays(m, kicks);
  score_shots(m, shots, kicks, calls);
  follow_kicks(m, kickers, in_play, own_half, contested, third, calls);
  return m;
}

std::string summary_text(const MatchSummary& m) {
  std::ostringstream out;
  const auto name = [](const std::string& t, const char* fallback) {  // a log's names are untrusted text
    return t.empty() ? std::string(fallback) : brain::printable(t, 64);
  };
  out << name(m.team_l, "left") << " " << m.side[0].goals << " - " << m.side[1].goals << " "
      << name(m.team_r, "right") << " after " << m.cycles << " cycles\n";
  const int in_play = m.ball_left_half + m.ball_right_half;
  const auto share = [&](int n) { return in_play > 0 ? 100.0 * n / in_play : 0.0; };
  out.setf(std::ios::fixed);
  out.precision(0);
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    const int half = k == 0 ? m.ball_left_half : m.ball_right_half;
    out << (k == 0 ? "left " : "right") << "  kicks " << p.kicks << " in " << p.possessions
        << " possessions (" << std::setprecision(1)
        << (p.possessions > 0 ? static_cast<double>(p.kicks) / p.possessions : 0.0) << std::setprecision(0)
        << " a possession), shots " << p.shots << ", goalie catches " << p.catches
        << "; ball in this side's half " << half << " play-on cycles (" << share(half) << "%)\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  shots within " << kShotRanges[0] << " m of the goal "
        << p.shots_from[0] << " (" << p.scored_from[0] << " scored), " << kShotRanges[0] << "-"
        << kShotRanges[1] << " m " << p.shots_from[1] << " (" << p.scored_from[1] << "), beyond "
        << kShotRanges[1] << " m " << p.shots_from[2] << " (" << p.scored_from[2] << ")\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  kicks in play in its own half " << p.own_half_kicks
        << ": its own touch next after " << p.own_half_kept << " ("
        << (p.own_half_kicks > 0 ? 100.0 * p.own_half_kept / p.own_half_kicks : 0.0) << "%)\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  passes in play " << p.passes << ": completed "
        << p.passes_completed << " (" << (p.passes > 0 ? 100.0 * p.passes_completed / p.passes : 0.0)
        << "%); from its own third " << p.passes_from[0] << ", the middle " << p.passes_from[1]
        << ", the other side's " << p.passes_from[2] << ", the other side's touch next after "
        << p.passes_lost_from[0] << ", " << p.passes_lost_from[1] << ", " << p.passes_lost_from[2] << "\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  passes in play by number (the other side's touch next):";
    for (std::size_t u = 1; u < p.passes_by.size(); ++u)
      if (p.passes_by[u] > 0) out << " " << u << ": " << p.passes_by[u] << " (" << p.passes_lost_by[u] << ")";
    out << "\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  kicks in play " << p.kicks_in_play
        << ": another player's kick, tackle or catch in the same cycle, a teammate's " << p.kicks_with_mate
        << ", an opponent's " << p.kicks_with_opponent << "\n";
  }
  out << "contests in play (both sides touched the ball in one cycle) " << m.contests
      << ": the next kick left's " << m.contests_next[0] << ", right's " << m.contests_next[1] << "\n";
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  fouls called against it " << p.fouls
        << "; players shown a card: yellow " << p.yellow_cards << ", red " << p.red_cards << "\n";
  }
  for (int k = 0; k < 2; ++k) {
    const SidePlay& p = m.side[static_cast<std::size_t>(k)];
    out << (k == 0 ? "left " : "right") << "  had the ball (its kick last) " << p.held << " play-on cycles ("
        << share(p.held) << "%)\n";
  }
  int taken = 0, dropped = 0, longest = 0;
  for (const SetPlay& s : m.set_plays) {
    (s.dropped ? dropped : taken) += 1;
    if (s.cycles > longest) longest = s.cycles;
  }
  out << "set plays: " << m.set_plays.size() << " (" << taken << " taken, " << dropped
      << " dropped by the referee), the longest " << longest << " cycles\n";
  for (const char side : {'l', 'r'}) {
    const char other = side == 'l' ? 'r' : 'l';
    int n = 0, lost = 0, conceded = 0;
    for (const SetPlay& s : m.set_plays) {
      if (s.taker != side || s.cycles == 0) continue;  // a call replaced at once (a foul's, by its free kick)
      ++n;
      lost += s.next_touch == other;
      conceded += s.goal == other;
    }
    out << (side == 'l' ? "left " : "right") << "  set plays " << n << ": the other side's touch next after "
        << lost << ", its goal before the next set play after " << conceded << "\n";
  }
  for (const SetPlay& s : m.set_plays) {
    out << "  " << s.start << " " << s.mode << " (" << s.taker << ") " << s.cycles << " cycles"
        << (s.dropped ? ", dropped" : "");
    if (s.next_touch) out << ", next touch " << s.next_touch;
    if (s.goal) out << ", then a goal by " << s.goal;
    out << "\n";
  }
  return out.str();
}

}  // namespace view
