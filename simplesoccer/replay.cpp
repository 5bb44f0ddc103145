#include "simplesoccer/replay.hpp"

#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "simplesoccer/scripted.hpp"
#include "simplesoccer/text_file.hpp"

namespace simplesoccer {

Recorder::Recorder(const Game& game) : game_(game) {
  const Config& c = game.config();
  replay_.length = c.length;
  replay_.width = c.width;
  replay_.goal_width = c.goal_width;
  replay_.centre_circle_radius = c.centre_circle_radius;
  for (int p = 0; p < game.player_count(); ++p) replay_.teams.push_back(game.team(p));
  capture();
}

void Recorder::capture() {
  Frame f;
  f.tick = game_.tick_count();
  f.ball = game_.ball();
  f.score = game_.stats().goals;
  if (f.tick > 0) {
    f.kicker = game_.last_events().kicker;
    f.goal_for = game_.last_events().goal ? index(game_.last_events().goal_for) : -1;
  }
  for (int p = 0; p < game_.player_count(); ++p) f.players.push_back({game_.player_cell(p), game_.facing(p)});
  replay_.frames.push_back(std::move(f));
}

const Replay& Recorder::finish() {
  replay_.end_reason = name(game_.end_reason());
  return replay_;
}

void write_replay(std::ostream& out, const Replay& r) {
  out << "simplesoccer-replay 1\n";
  out << "field " << r.length << ' ' << r.width << ' ' << r.goal_width << ' ' << r.centre_circle_radius
      << '\n';
  out << "teams ";
  for (const Side s : r.teams) out << (s == Side::West ? 'W' : 'E');
  out << '\n';
  for (const Frame& f : r.frames) {
    out << "frame " << f.tick << ' ' << f.ball.x << ' ' << f.ball.y << ' ' << f.score[0] << ' ' << f.score[1]
        << ' ' << f.kicker << ' ' << f.goal_for;
    for (const FramePlayer& p : f.players) out << ' ' << p.cell.x << ' ' << p.cell.y << ' ' << p.facing;
    out << '\n';
  }
  out << "end " << r.end_reason << '\n';
}

void save_replay(const std::string& path, const Replay& r) {
  std::ofstream out(path);
  if (!out) throw ReplayError(path + ": cannot write the replay");
  write_replay(out, r);
  if (!out) throw ReplayError(path + ": error while writing the replay");
}

namespace {

class LineParser {
 public:
  explicit LineParser(const std::string& source) : source_(source) {}
  [[noreturn]] void fail(const std::string& msg) const {
    throw ReplayError(source_ + ":" + std::to_string(line_) + ": " + msg);
  }
  // Reads the next line, which must start with `keyword`; the rest is left in `rest`.
  bool next(std::istream& in, std::istringstream& rest, std::string& keyword) {
    std::string text;
    if (!std::getline(in, text)) return false;
    ++line_;
    rest.clear();
    rest.str(text);
    rest >> keyword;
    return true;
  }
  void expect(std::istream& in, std::istringstream& rest, const char* keyword) {
    std::string k;
    if (!next(in, rest, k) || k != keyword) fail(std::string("expected '") + keyword + "'");
  }

 private:
  std::string source_;
  int line_ = 0;
};

void parse_frame(LineParser& lp, std::istringstream& rest, Replay& r) {
  Frame f;
  rest >> f.tick >> f.ball.x >> f.ball.y >> f.score[0] >> f.score[1] >> f.kicker >> f.goal_for;
  f.players.resize(r.teams.size());
  for (FramePlayer& p : f.players) rest >> p.cell.x >> p.cell.y >> p.facing;
  std::string extra;
  if (!rest || (rest >> extra)) lp.fail("malformed frame (expected 7 numbers and 3 per player)");
  r.frames.push_back(std::move(f));
}

}  // namespace

Replay read_replay(std::istream& in, const std::string& source) {
  LineParser lp(source);
  std::istringstream rest;
  Replay r;
  int version = 0;
  lp.expect(in, rest, "simplesoccer-replay");
  if (!(rest >> version) || version != 1) lp.fail("unsupported replay version");
  lp.expect(in, rest, "field");
  if (!(rest >> r.length >> r.width >> r.goal_width >> r.centre_circle_radius))
    lp.fail("malformed field line");
  // The bounds of a simulator configuration (config.cpp), so a viewer never draws a giant field.
  if (r.length < 1 || r.length > 1001 || r.width < 1 || r.width > 1001 || r.goal_width < 1 ||
      r.goal_width > r.width || r.centre_circle_radius < 0 || r.centre_circle_radius > r.length)
    lp.fail("field out of range (length and width 1..1001, goal width at most the width)");
  lp.expect(in, rest, "teams");
  std::string teams;
  rest >> teams;
  for (const char t : teams) {
    if (t != 'W' && t != 'E') lp.fail("teams must be a string of W and E");
    r.teams.push_back(t == 'W' ? Side::West : Side::East);
  }
  std::string keyword;
  while (lp.next(in, rest, keyword)) {
    if (keyword == "end") {
      rest >> r.end_reason;
      if (r.end_reason.empty() || r.end_reason.size() > 40 ||
          r.end_reason.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos)
        lp.fail("the end reason must be a word of lower-case letters and underscores");
      if (r.frames.empty()) lp.fail("replay has no frames");
      return r;
    }
    if (keyword != "frame") lp.fail("expected 'frame' or 'end', got '" + keyword + "'");
    parse_frame(lp, rest, r);
  }
  lp.fail("missing 'end' line (truncated replay?)");
}

Replay load_replay(const std::string& path) {
  const TextFile f = read_text_file(path);
  if (!f.text) throw ReplayError(path + ": the replay: " + f.problem);
  std::istringstream in(*f.text);
  return read_replay(in, path);
}

Replay play_demo(const Config& config, int west_players, int east_players, std::uint64_t seed) {
  Game game(config, west_players, east_players, seed);
  Recorder rec(game);
  BallChasers chasers(game);
  while (!game.over()) {
    chasers.command(game);
    game.tick();
    rec.capture();
  }
  return rec.finish();
}

}  // namespace simplesoccer
