#include "view/passes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "brain/text_io.hpp"
#include "rcss/say.hpp"

namespace view {
namespace {

constexpr double kBallSpeedMax = 3.0;  // rcssserver's default ball_speed_max: librcsc's scale
constexpr double kMeetSlack = 0.3;     // metres short of the receive point: the ball is there
constexpr int kFollow = 100;           // cycles after the kick a next touch is looked for
constexpr int kLookBack = 30;          // cycles before the kick the taker is looked for in the passer's view
constexpr double kSeenFar = 40;        // metres: rcssserver's team_far_length, beyond which nobody is seen
constexpr double kFelt = 3;            // metres: its visible_distance, within which everybody is

struct Said {
  char side;
  int unum;
  rcss::say::Pass pass;
};

// "TIME,STEP\tRecv TEAM_UNUM: ...(say "MESSAGE")...": the passes said, by cycle.
std::multimap<int, Said> said_passes(const GameLog& log, std::string_view rcl, const std::string& source) {
  std::multimap<int, Said> out;
  int line = 0;
  for (std::size_t at = 0; at < rcl.size();) {
    const std::size_t end = std::min(rcl.find('\n', at), rcl.size());
    const std::string_view l = rcl.substr(at, end - at);
    at = end + 1;
    ++line;
    const std::size_t recv = l.find("\tRecv "), colon = l.find(": ");
    if (recv == std::string_view::npos || colon == std::string_view::npos || colon < recv) continue;
    const std::size_t say = l.find("(say \"", colon);
    if (say == std::string_view::npos) continue;
    int time = 0;
    if (const auto r = std::from_chars(l.data(), l.data() + l.size(), time);
        r.ec != std::errc() || *r.ptr != ',')
      throw std::runtime_error(source + ":" + std::to_string(line) + ": a say without its time");
    const std::string_view who = l.substr(recv + 6, colon - recv - 6);  // TEAM_UNUM
    const std::size_t bar = who.rfind('_');
    if (bar == std::string_view::npos) continue;
    const std::string team(who.substr(0, bar));
    int unum = 0;
    std::from_chars(who.data() + bar + 1, who.data() + who.size(), unum);
    const char side = team == log.team_l ? 'l' : team == log.team_r ? 'r' : 0;
    if (!side || unum < 1 || unum > 11) continue;
    const std::size_t close = l.find('"', say + 6);
    if (close == std::string_view::npos) continue;
    const rcss::say::Heard h = rcss::say::decode(l.substr(say + 6, close - say - 6), kBallSpeedMax);
    if (!h.pass) continue;
    // librcsc's places are its team's, attacking toward +x: the right side's are turned round
    rcss::say::Pass p = *h.pass;
    if (side == 'r')
      for (rcss::say::Point* v : {&p.receive_point, &p.ball.pos, &p.ball.vel}) *v = {-v->x, -v->y};
    out.emplace(time, Said{side, unum, p});
  }
  return out;
}

// The cycles the said ball rolls before it has come as far as the receive point.
int meeting_cycles(const rcss::say::Pass& p) {
  const double d = std::hypot(p.receive_point.x - p.ball.pos.x, p.receive_point.y - p.ball.pos.y);
  double roll = 0, step = std::hypot(p.ball.vel.x, p.ball.vel.y);
  for (int c = 1; c <= kFollow; ++c) {
    roll += step;
    step *= kLoggedBallDecay;
    if (roll >= d - kMeetSlack) return c;
  }
  return kFollow;
}

const LoggedPlayer* logged(const Show& show, char side, int unum) {
  for (const LoggedPlayer& p : show.players)
    if (p.side == side && p.unum == unum) return &p;
  return nullptr;
}

// Whether `other` lies inside `viewer`'s view cone (or close enough to be seen whatever its head faces).
bool in_view(const LoggedPlayer& viewer, const LoggedPlayer& other) {
  const double dx = other.x - viewer.x, dy = other.y - viewer.y, d = std::hypot(dx, dy);
  if (d <= kFelt) return true;
  const double off =
      std::remainder(std::atan2(dy, dx) * 180 / std::numbers::pi - viewer.body - viewer.neck, 360);
  return d < kSeenFar && std::abs(off) <= viewer.view / 2;
}

// The bucket of taker_in_view: the cycles before the kick at show `kick` that the taker was
// last in the passer's view.
std::size_t last_in_view(const GameLog& log, std::size_t kick, const Said& passer,
                         const LoggedPlayer& taker) {
  for (std::size_t back = 0; back <= kLookBack && back <= kick; ++back) {
    const Show& sh = log.shows[kick - back];
    const LoggedPlayer *me = logged(sh, passer.side, passer.unum), *them = logged(sh, taker.side, taker.unum);
    if (me && them && me->view > 0 && in_view(*me, *them)) return back <= 1 ? 0 : back <= 10 ? 1 : 2;
  }
  return 3;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::size_t band(double speed) {
  return static_cast<std::size_t>(std::upper_bound(kPassSpeedBands.begin(), kPassSpeedBands.end(), speed) -
                                  kPassSpeedBands.begin());
}

}  // namespace

std::array<PassAudit, 2> audit_passes(const GameLog& log, std::string_view rcl, const std::string& source) {
  std::array<PassAudit, 2> audit{};
  std::map<int, std::size_t> show_at;  // cycle -> index in log.shows
  for (std::size_t i = 0; i < log.shows.size(); ++i) show_at.emplace(log.shows[i].time, i);
  const std::multimap<int, Said> said = said_passes(log, rcl, source);
  for (const auto& [time, s] : said) {
    const auto now = show_at.find(time), next = show_at.find(time + 1);
    if (now == show_at.end() || next == show_at.end()) continue;
    const Show& kick = log.shows[now->second];
    if (log.modes[static_cast<std::size_t>(kick.mode)] != "play_on") continue;
    // two passers of a side in one cycle: their kicks add up and neither's pass is what it said
    const auto [lo, hi] = said.equal_range(time);
    if (std::count_if(lo, hi, [&](const auto& o) { return o.second.side == s.side; }) > 1) continue;
    PassAudit& a = audit[s.side == 'l' ? 0 : 1];
    ++a.said;
    const Show& after = log.shows[next->second];
    const double given = std::hypot(after.ball_vx, after.ball_vy) / kLoggedBallDecay;
    PassBand& b = a.by_speed[band(std::hypot(s.pass.ball.vel.x, s.pass.ball.vel.y))];
    ++b.said;
    b.given += given;
    const int meet = meeting_cycles(s.pass);
    const auto receiver_from_point = [&](int cycle) -> std::optional<double> {
      const auto at = show_at.find(cycle);
      if (at == show_at.end()) return std::nullopt;
      const LoggedPlayer* p = logged(log.shows[at->second], s.side, s.pass.receiver);
      if (!p) return std::nullopt;
      return std::hypot(p->x - s.pass.receive_point.x, p->y - s.pass.receive_point.y);
    };
    const std::optional<double> from_kick = receiver_from_point(time),
                                from_meeting = receiver_from_point(time + meet);
    if (from_kick && from_meeting) {
      a.receiver_at_kick.push_back(*from_kick);
      a.receiver_at_meeting.push_back(*from_meeting);
    }
    bool found = false;
    for (std::size_t i = next->second + 1; i < log.shows.size() && !found; ++i) {
      const Show &prev = log.shows[i - 1], &sh = log.shows[i];
      if (sh.time > time + kFollow || log.modes[static_cast<std::size_t>(sh.mode)] != "play_on") break;
      for (const LoggedPlayer& p : sh.players) {
        if (!played_ball(p, prev)) continue;
        found = true;
        if (p.side != s.side) {
          ++a.to_opponent;
          ++b.taken;
          a.taken_on_way += sh.time - 1 - time < meet;
          ++a.taker_in_view[last_in_view(log, now->second, s, p)];
        } else {
          ++(p.unum == s.pass.receiver ? a.to_receiver : p.unum == s.unum ? a.to_passer : a.to_mate);
        }
        break;
      }
    }
    a.untouched += !found;
  }
  return audit;
}

std::string passes_text(const GameLog& log, const std::array<PassAudit, 2>& audit) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  for (int k = 0; k < 2; ++k) {
    const PassAudit& a = audit[static_cast<std::size_t>(k)];
    const std::string& team = k == 0 ? log.team_l : log.team_r;
    out.precision(0);
    out << (k == 0 ? "left " : "right") << "  " << brain::printable(team.empty() ? "?" : team, 64)
        << ": passes said in play " << a.said << "; next touch the receiver's " << a.to_receiver
        << ", the passer's " << a.to_passer << ", another teammate's " << a.to_mate << ", the other side's "
        << a.to_opponent << " (" << a.taken_on_way << " before the ball reached the receive point), nobody's "
        << a.untouched << "\n";
    if (a.to_opponent > 0) {
      const std::array<int, 4>& v = a.taker_in_view;
      out << "       the other side's taker last in the passer's view cone: at the kick " << v[0]
          << ", 2-10 cycles before " << v[1] << ", 11-30 before " << v[2] << ", not in 30 cycles " << v[3]
          << "\n";
    }
    if (!a.receiver_at_kick.empty()) {
      out.precision(1);
      out << "       the receiver from the receive point (median): " << median(a.receiver_at_kick)
          << " m at the kick, " << median(a.receiver_at_meeting) << " m when the ball got there\n";
    }
    for (std::size_t i = 0; i < a.by_speed.size(); ++i) {
      const PassBand& b = a.by_speed[i];
      if (b.said == 0) continue;
      out.precision(1);
      out << "       said at ";
      if (i == 0)
        out << "under " << kPassSpeedBands[0];
      else if (i == kPassSpeedBands.size())
        out << kPassSpeedBands.back() << " or more";
      else
        out << kPassSpeedBands[i - 1] << "-" << kPassSpeedBands[i];
      out.precision(2);
      out << " m a cycle: " << b.said << ", the kick gave " << b.given / b.said
          << " on average, the other side's touch next after " << b.taken << "\n";
    }
  }
  return out.str();
}

}  // namespace view
