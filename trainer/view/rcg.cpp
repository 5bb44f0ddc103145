#include "view/rcg.hpp"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <stdexcept>

#include "brain/text_io.hpp"
#include "rcss/sexp.hpp"

namespace view {
namespace {

class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  GameLog read() {
    const std::string_view head = next_line();
    if (head.size() < 4 || head.substr(0, 3) != "ULG")
      fail(head.empty() ? "empty file: not an rcssserver game log"
                        : "not a text game log (no ULG4, ULG5 or ULG6 header; binary logs are not read, "
                          "gzip-compressed text logs are)");
    log_.version = head[3] - '0';
    if (head.size() != 4 || log_.version < 4 || log_.version > 6)
      fail("game log version '" + brain::printable(head, 20) + "': this reader takes ULG4, ULG5 and ULG6");
    while (at_ < text_.size()) {
      const std::string_view line = next_line();
      // msg records are free text: a team graphic's XPM rows hold unescaped quotes and brackets.
      if (line.empty() || line.substr(0, 5) == "(msg ") continue;
      if (!sexp_.parse(line)) fail("unreadable record: " + std::string(sexp_.error()));
      record(sexp_.message());
    }
    if (log_.shows.empty()) fail("the log holds no show record");
    return std::move(log_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line_) + ": " + what);
  }

  std::string_view next_line() {
    const std::size_t end = std::min(text_.find('\n', at_), text_.size());
    std::string_view line = text_.substr(at_, end - at_);
    at_ = end + 1;
    ++line_;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
    if (line.size() > rcss::Sexp::kMaxText)
      fail("a record longer than " + std::to_string(rcss::Sexp::kMaxText) + " bytes");
    return line;
  }

  // Finite and within 10 km: the page holds positions as whole centimetres.
  double number(const rcss::Node& n, const char* what) const {
    const auto v = n.number();
    if (!v || !std::isfinite(*v) || std::abs(*v) > 1e4)
      fail(std::string("expected a number for ") + what + ", got '" + brain::printable(n.text(), 30) + "'");
    return *v;
  }
  int integer(const rcss::Node& n, const char* what) const {
    const auto v = n.integer();
    if (!v)
      fail(std::string("expected an integer for ") + what + ", got '" + brain::printable(n.text(), 30) + "'");
    return *v;
  }

  void record(const rcss::Node& m) {
    const rcss::Node tag = m.first();
    if (!tag.is_atom()) fail("a record that does not start with its kind");
    if (tag.is_atom("show")) return show(tag.next());
    if (tag.is_atom("playmode")) {
      const rcss::Node mode = tag.next().next();
      if (!mode.is_atom()) fail("a playmode record without a mode");
      mode_ = mode_index(std::string(mode.text()));
      if (log_.mode_changes.size() >= kMaxShows)
        fail("more than " + std::to_string(kMaxShows) + " playmode records");
      log_.mode_changes.push_back({integer(tag.next(), "the playmode's time"), mode_});
      return;
    }
    if (tag.is_atom("team")) {
      const rcss::Node l = tag.next().next(), r = l.next(), sl = r.next(), sr = sl.next();
      if (!l.is_atom() || !r.is_atom()) fail("a team record without both team names");
      log_.team_l = std::string(l.text()) == "null" ? "" : std::string(l.text());
      log_.team_r = std::string(r.text()) == "null" ? "" : std::string(r.text());
      score_l_ = integer(sl, "the left score");
      score_r_ = integer(sr, "the right score");
      return;
    }
    // server_param, player_param, player_type, msg and drawing records: nothing to draw.
  }

  int mode_index(const std::string& raw) {
    const std::string name = brain::printable(raw, 40);
    for (std::size_t i = 0; i < log_.modes.size(); ++i)
      if (log_.modes[i] == name) return static_cast<int>(i);
    if (log_.modes.size() >= 64) fail("more than 64 distinct play modes");
    log_.modes.push_back(name);
    return static_cast<int>(log_.modes.size() - 1);
  }

  void show(rcss::Node n) {
    if (log_.shows.size() >= kMaxShows) fail("more than " + std::to_string(kMaxShows) + " show records");
    Show s;
    s.time = integer(n, "the show's time");
    s.mode = log_.modes.empty() ? mode_index("before_kick_off") : mode_;
    s.score_l = score_l_;
    s.score_r = score_r_;
    bool ball = false;
    for (rcss::Node item = n.next(); item.valid(); item = item.next()) {
      const rcss::Node id = item.first();
      if (!id.is_list()) continue;  // e.g. a (pm ...) or (tm ...) of older versions
      const rcss::Node kind = id.first();
      if (kind.is_atom("b")) {
        s.ball_x = number(id.next(), "the ball's x");
        s.ball_y = number(id.next().next(), "the ball's y");
        const rcss::Node vx = id.next().next().next();
        if (vx.valid()) {  // versions 4-6 give the velocity; take it when it is there
          s.ball_vx = number(vx, "the ball's x velocity");
          s.ball_vy = number(vx.next(), "the ball's y velocity");
        }
        ball = true;
      } else if (kind.is_atom("l") || kind.is_atom("r")) {
        player(kind, id, s);
      }
    }
    if (!ball) fail("a show record without the ball");
    log_.shows.push_back(std::move(s));
  }

  // ((side unum) type state x y vx vy body neck ...): state 0 is a player not on the field.
  void player(const rcss::Node& side, const rcss::Node& id, Show& s) {
    if (s.players.size() >= 22) fail("more than 22 players in a show record");
    LoggedPlayer p;
    p.side = side.text()[0];
    p.unum = integer(side.next(), "a player's number");
    if (p.unum < 1 || p.unum > 11) fail("player number " + std::to_string(p.unum) + " (expected 1 to 11)");
    const rcss::Node type = id.next(), state = type.next(), x = state.next(), y = x.next(), vx = y.next(),
                     vy = vx.next(), body = vy.next();
    if (!state.is_atom()) fail("a player without its state");
    std::string_view st = state.text();
    const bool hex = st.substr(0, 2) == "0x";
    if (hex) st.remove_prefix(2);
    unsigned long flags = 0;
    const auto [end, err] = std::from_chars(st.data(), st.data() + st.size(), flags, hex ? 16 : 10);
    if (err != std::errc() || end != st.data() + st.size() || st.empty())
      fail("a player state '" + brain::printable(state.text(), 20) + "' that is not a number");
    if (flags == 0) return;
    p.x = number(x, "a player's x");
    p.y = number(y, "a player's y");
    p.body = number(body, "a player's body direction");
    if (const rcss::Node neck = body.next(); neck.is_atom()) p.neck = number(neck, "a player's neck angle");
    for (rcss::Node part = body.next(); part.valid(); part = part.next())
      if (part.is_list() && part.first().is_atom("v") && part.first().next().next().is_atom())
        p.view = number(part.first().next().next(), "a player's view width");
    p.state = flags;
    s.players.push_back(p);
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t at_ = 0;
  int line_ = 0;
  rcss::Sexp sexp_;
  GameLog log_;
  int mode_ = 0, score_l_ = 0, score_r_ = 0;
};

}  // namespace

bool played_ball(const LoggedPlayer& p, const Show& before) {
  if ((p.state & kLoggedKick) && !(p.state & kLoggedKickFault)) return true;
  if ((p.state & kLoggedCatch) && !(p.state & kLoggedCatchFault)) return true;
  if (!(p.state & kLoggedTackle) || (p.state & kLoggedTackleFault)) return false;
  return std::none_of(before.players.begin(), before.players.end(), [&](const LoggedPlayer& b) {
    return b.side == p.side && b.unum == p.unum && (b.state & kLoggedTackle);
  });
}

bool is_gzip(std::string_view data) { return data.size() >= 2 && data[0] == '\x1f' && data[1] == '\x8b'; }

std::string gunzip(std::string_view data, const std::string& source, std::size_t max_bytes) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK)  // 15: the largest window; +16: a gzip header and trailer
    throw std::runtime_error(source + ": zlib cannot start decompressing");
  struct End {
    z_stream& z;
    ~End() { inflateEnd(&z); }
  } end{z};
  const auto fail = [&](const std::string& what) -> void { throw std::runtime_error(source + ": " + what); };
  std::string text;
  char chunk[1 << 16];
  std::size_t at = 0;  // of `data`, what zlib has been given
  for (;;) {
    if (z.avail_in == 0 && at < data.size()) {
      const std::size_t n = std::min<std::size_t>(data.size() - at, UINT_MAX);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + at));
      z.avail_in = static_cast<uInt>(n);
      at += n;
    }
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    const int r = inflate(&z, Z_NO_FLUSH);
    if (r == Z_DATA_ERROR || r == Z_NEED_DICT || r == Z_STREAM_ERROR)
      fail(std::string("corrupt gzip stream (zlib: ") + (z.msg ? z.msg : "invalid data") + ")");
    if (r == Z_MEM_ERROR) fail("out of memory decompressing the gzip stream");
    text.append(chunk, sizeof chunk - z.avail_out);
    if (text.size() > max_bytes)
      fail("decompresses to more than " + std::to_string(max_bytes) + " bytes (the limit of a log's text)");
    const std::size_t left = z.avail_in + (data.size() - at);
    if (r == Z_STREAM_END) {
      if (left == 0) return text;
      // gzip allows members one after another; anything else after the end is damage.
      if (!is_gzip(data.substr(data.size() - left))) fail("corrupt gzip stream (bytes after its end)");
      inflateReset(&z);
      continue;
    }
    // Without input left, zlib makes no progress (Z_BUF_ERROR) short of the stream's end.
    if (left == 0 && z.avail_out != 0)
      fail("truncated gzip stream (the file ends before the compressed data)");
  }
}

std::string read_log_text(const std::string& path, std::string_view what, std::size_t max_bytes) {
  std::string bytes = brain::read_text_file(path, what, max_bytes);
  return is_gzip(bytes) ? gunzip(bytes, path, max_bytes) : bytes;
}

GameLog parse_rcg(std::string_view text, const std::string& source) {
  if (is_gzip(text)) return Reader(gunzip(text, source, brain::kMaxTextFileBytes), source).read();
  return Reader(text, source).read();
}

GameLog load_rcg(const std::string& path) {
  const std::string text = read_log_text(path, "game log");
  return Reader(text, path).read();
}

}  // namespace view
