// The game log reader and the page that plays a game back, on a real rcssserver 19 log
// (fixtures/README.md): what the page draws at a cycle is where the log puts ball and player,
// and its panel shows the rule that fired then. The browser tests need Chromium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "brain/text_io.hpp"
#include "support/chromium.hpp"
#include "support/error_of.hpp"
#include "support/gzip.hpp"
#include "support/scratch_dir.hpp"
#include "support/source_path.hpp"
#include "view/match.hpp"
#include "view/page.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::error_of;

const std::string kGame = test_support::source_path("tests/view/fixtures/game.rcg");
const std::string kCycles = test_support::source_path("tests/view/fixtures/cycles.csv");

TEST(Rcg, ReadsARealGameLog) {
  const view::GameLog log = view::load_rcg(kGame);
  EXPECT_EQ(log.version, 6);
  EXPECT_EQ(log.team_l, "FuzzySoccer");
  EXPECT_EQ(log.team_r, "");
  ASSERT_EQ(log.shows.size(), 200u);
  // (show 150 ((b) 4.2819 -0.0579 ...) ((l 1) 0 0x1 0.6523 0.3279 0.2466 0.0017 -2.39 0 ...) ...):
  // of the 22 player slots only ours is on the field.
  const view::Show& s = log.shows[149];
  EXPECT_EQ(s.time, 150);
  EXPECT_DOUBLE_EQ(s.ball_x, 4.2819);
  EXPECT_DOUBLE_EQ(s.ball_y, -0.0579);
  ASSERT_EQ(s.players.size(), 1u);
  EXPECT_EQ(s.players[0].side, 'l');
  EXPECT_EQ(s.players[0].unum, 1);
  EXPECT_DOUBLE_EQ(s.players[0].x, 0.6523);
  EXPECT_DOUBLE_EQ(s.players[0].body, -2.39);
  EXPECT_EQ(log.modes[static_cast<std::size_t>(s.mode)], "play_on");
  EXPECT_EQ(log.shows.back().score_l, 2);  // the two goals of the game
}

// Versions 4 and 5 (rcssserver 19 with server::game_log_version=4 or 5): a few lines of each.
TEST(Rcg, ReadsVersions4And5) {
  const view::GameLog v4 = view::load_rcg(test_support::source_path("tests/view/fixtures/v4.rcg"));
  EXPECT_EQ(v4.version, 4);
  ASSERT_EQ(v4.shows.size(), 3u);
  EXPECT_EQ(v4.shows[1].time, 51);
  EXPECT_DOUBLE_EQ(v4.shows[1].ball_x, 25.4983);
  ASSERT_EQ(v4.shows[1].players.size(), 1u);
  EXPECT_DOUBLE_EQ(v4.shows[1].players[0].x, 13.9854);
  EXPECT_DOUBLE_EQ(v4.shows[1].players[0].body, 0.534);
  const view::GameLog v5 = view::load_rcg(test_support::source_path("tests/view/fixtures/v5.rcg"));
  EXPECT_EQ(v5.version, 5);
  ASSERT_EQ(v5.shows.size(), 3u);
  EXPECT_DOUBLE_EQ(v5.shows[1].ball_y, 2.8607);
  EXPECT_DOUBLE_EQ(v5.shows[1].players[0].y, 1.2236);
  EXPECT_EQ(v5.team_l, "FuzzySoccer");
}

TEST(Rcg, BadLogsAreLocatedErrors) {
  const std::string text = brain::read_text_file(kGame);
  const std::size_t cut = text.find("(show 120 ") + 700;  // inside the show of cycle 120
  const int line =
      static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(cut), '\n')) + 1;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "g.rcg:1: empty file"},
      {"hello world\n", "g.rcg:1: not a text game log"},
      {std::string("\x1f\x8b\x08\x00", 4), "g.rcg: truncated gzip stream"},  // gzip is read: a cut one
      {std::string("\x1f\x8d\x08\x00", 4), "g.rcg:1: not a text game log"},
      {"ULG3\n", "g.rcg:1: game log version 'ULG3'"},
      {"ULG6\n(playmode 1 play_on)\n", "g.rcg:2: the log holds no show record"},
      {"ULG6\n(show 1 ((b) 0 x 0 0))\n", "g.rcg:2: expected a number for the ball's y"},
      {"ULG6\n(show 1 ((b) nan 0 0 0))\n", "g.rcg:2: expected a number for the ball's x, got 'nan'"},
      {"ULG6\n(show 1 ((b) 0 1e300 0 0))\n", "g.rcg:2: expected a number for the ball's y"},
      {"ULG6\n(show 1 ((b) 0 0 0 0) ((l 12) 0 0x1 0 0 0 0 0 0))\n", "g.rcg:2: player number 12"},
      {"ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 zz 0 0 0 0 0 0))\n", "g.rcg:2: a player state 'zz'"},
      {text.substr(0, cut), "g.rcg:" + std::to_string(line) + ": unreadable record"},
  };
  // A team graphic's XPM rows in a msg record hold unescaped quotes and brackets: skipped.
  const view::GameLog logo = view::parse_rcg(
      "ULG6\n(msg 1 1 \"(team_graphic_l (0 0 \"8 8 2 1\" \"a c #000000\" \"( c None\" \"a(aaaaaa\"))\")\n"
      "(show 1 ((b) 1 2 0 0))\n",
      "logo.rcg");
  EXPECT_EQ(logo.shows.size(), 1u);
  for (const auto& [input, expected] : cases) {
    const std::string err = error_of([&] { view::parse_rcg(input, "g.rcg"); });
    EXPECT_NE(err.find(expected), std::string::npos) << expected << "\ngot: " << err;
  }
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// rcssserver with server::game_log_compression writes GAME.rcg.gz: it reads as the plain log
// does, known by gzip's magic bytes whatever the name, and summarises the same.
TEST(Rcg, AGzippedLogReadsAsThePlainOne) {
  const test_support::ScratchDir dir("rcg-gz");
  for (const char* fixture : {"game.rcg", "v4.rcg", "v5.rcg"}) {
    const std::string path = test_support::source_path(std::string("tests/view/fixtures/") + fixture);
    const std::string text = brain::read_text_file(path);
    const view::GameLog plain = view::load_rcg(path);
    write_file(dir.path() / "game.rcg.gz", test_support::gzipped(text));
    write_file(dir.path() / "named-plain.rcg", test_support::gzipped(text, Z_BEST_SPEED));
    // gzip allows members one after another (zcat reads them as one text)
    const std::size_t half = text.find('\n', text.size() / 2) + 1;
    write_file(dir.path() / "two-members.rcg.gz",
               test_support::gzipped(text.substr(0, half)) + test_support::gzipped(text.substr(half)));
    for (const char* name : {"game.rcg.gz", "named-plain.rcg", "two-members.rcg.gz"}) {
      const view::GameLog log = view::load_rcg((dir.path() / name).string());
      EXPECT_TRUE(log == plain) << fixture << " as " << name;
      EXPECT_EQ(view::summary_text(view::summarise(log)), view::summary_text(view::summarise(plain)));
    }
    EXPECT_TRUE(view::parse_rcg(test_support::gzipped(text), "in memory") == plain) << fixture;
  }
  EXPECT_EQ(view::load_rcg((dir.path() / "game.rcg.gz").string()).shows.size(), 3u);  // v5.rcg, the last
}

TEST(Rcg, TruncatedOrCorruptGzipIsAnErrorNamingTheFile) {
  const test_support::ScratchDir dir("rcg-gz-bad");
  const std::string gz = test_support::gzipped(brain::read_text_file(kGame));
  std::string flipped = gz;
  for (std::size_t i = gz.size() / 2; i < gz.size() / 2 + 16; ++i)
    flipped[i] = static_cast<char>(~flipped[i]);
  const std::vector<std::pair<std::string, std::string>> cases{
      {gz.substr(0, gz.size() / 2), "truncated gzip stream"},
      {gz.substr(0, gz.size() - 4), "truncated gzip stream"},  // the trailer's length missing
      {gz.substr(0, 10), "truncated gzip stream"},             // the header alone
      {flipped, "corrupt gzip stream"},
      {gz.substr(0, 10) + std::string(100, 'x'), "corrupt gzip stream"},
      {gz + "trailing bytes", "corrupt gzip stream (bytes after its end)"},
  };
  int n = 0;
  for (const auto& [bytes, expected] : cases) {
    const fs::path path = dir.path() / ("bad " + std::to_string(++n) + ".rcg.gz");
    write_file(path, bytes);
    const std::string err = error_of([&] { view::load_rcg(path.string()); });
    EXPECT_NE(err.find(path.string() + ": " + expected), std::string::npos) << expected << "\ngot: " << err;
  }
}

// A gzip bomb: the text is bounded as a plain file is (brain::kMaxTextFileBytes by default).
TEST(Rcg, AGzippedLogThatDecompressesPastTheLimitIsRefused) {
  const test_support::ScratchDir dir("rcg-gz-bomb");
  const fs::path path = dir.path() / "bomb.rcg.gz";
  write_file(path, test_support::gzipped(std::string(std::size_t{4} << 20, '0'), Z_BEST_COMPRESSION));
  EXPECT_LT(fs::file_size(path), 10000u);
  const std::string err = error_of([&] { view::read_log_text(path.string(), "game log", 1 << 20); });
  EXPECT_NE(err.find(path.string() + ": decompresses to more than 1048576 bytes"), std::string::npos) << err;
  EXPECT_EQ(view::read_log_text(path.string(), "game log", 4 << 20).size(), std::size_t{4} << 20);
}

TEST(Cycles, NonFiniteNumbersAreLocatedErrors) {
  const test_support::ScratchDir dir("cycles");
  std::string text = brain::read_text_file(kCycles);
  const std::size_t row3 = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;  // line 4
  std::size_t at = row3;
  for (int comma = 0; comma < 7; ++comma) at = text.find(',', at) + 1;  // estimated_x, the 8th column
  text.replace(at, text.find(',', at) - at, "nan");
  std::ofstream(dir.path() / "cycles.csv") << text;
  const std::string err = error_of([&] { view::load_cycles(dir.path() / "cycles.csv"); });
  EXPECT_NE(err.find("cycles.csv:4: column 'estimated_x': nan is not a finite number"), std::string::npos)
      << err;
}

TEST(Page, IsSelfContainedAndEscapesTheLogsTexts) {
  view::GameLog log = view::load_rcg(kGame);
  log.team_l = "</script><script>alert(1)</script>";
  log.team_r = "\xc3\x9cnited\xe2\x80\xa8";  // UTF-8 passes; U+2028 would end a JS line
  EXPECT_NE(view::game_page(log, {}, "t").find("\"\xc3\x9cnited\\u2028\""), std::string::npos);
  const std::string page = view::game_page(log, view::load_cycles(kCycles), "t");
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
  for (const char* part : {"<canvas", "id=\"play\"", "type=\"range\"", "id=\"why\"", "keydown"})
    EXPECT_NE(page.find(part), std::string::npos) << part;
}

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = test_support::chromium_binary();
    if (chromium_.empty())
      GTEST_SKIP() << "no chromium binary (install the Debian package `chromium` or set CHROMIUM)";
    log_ = view::load_rcg(kGame);
    cycles_ = view::load_cycles(kCycles);
    std::ofstream(dir_.path() / "game.html") << view::game_page(log_, cycles_, "fixture");
  }
  // Headless Chromium on the page opened at `cycle`, with `mode` (--dump-dom or --screenshot=F).
  int run(const std::string& mode, int cycle, const std::string& profile, const fs::path& out) const {
    return test_support::run_chromium(
        chromium_, dir_.path() / profile, "940,760", mode,
        "file://" + (dir_.path() / "game.html").string() + "#cycle=" + std::to_string(cycle), out);
  }

  test_support::ScratchDir dir_{"view"};
  std::string chromium_;
  view::GameLog log_;
  std::vector<view::PlayerCycle> cycles_;
};

// The canvas sits at the page's top left, 8 px per metre with a 5 m margin (page.cpp).
std::uint32_t px(double x) { return static_cast<std::uint32_t>(std::lround((x + 57.5) * 8)); }
std::uint32_t py(double y) { return static_cast<std::uint32_t>(std::lround((y + 39) * 8)); }

// Away from the white lines the ball could be mistaken for: the halfway line, the centre circle,
// the penalty and goal areas.
bool off_the_lines(double x, double y) {
  return std::abs(x) > 1.5 && std::abs(x) < 35 && std::abs(y) < 33 && std::abs(std::hypot(x, y) - 9.15) > 1.5;
}

TEST_F(Browser, DrawsBallAndPlayerWhereTheLogPutsThem) {
  std::vector<const view::Show*> picked;  // two cycles well apart, the ball away from the player
  for (const view::Show& s : log_.shows)
    if (s.time >= 20 && s.players.size() == 1 &&
        std::hypot(s.ball_x - s.players[0].x, s.ball_y - s.players[0].y) > 4 &&
        off_the_lines(s.ball_x, s.ball_y) && (picked.empty() || s.time > picked.back()->time + 60))
      picked.push_back(&s);
  ASSERT_GE(picked.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const view::Show& s = *picked[k];
    const fs::path shot = dir_.path() / ("shot-" + std::to_string(k) + ".png");
    ASSERT_EQ(run("--screenshot='" + shot.string() + "'", s.time, "profile-" + std::to_string(k),
                  dir_.path() / "log"),
              0);
    const test_support::Image img = test_support::decode_png(test_support::read_file(shot));
    const test_support::Rgb ball = test_support::pixel(img, px(s.ball_x), py(s.ball_y));
    const test_support::Rgb player = test_support::pixel(img, px(s.players[0].x), py(s.players[0].y));
    std::printf("[  page    ] cycle %d: ball (%.2f, %.2f) rgb %d,%d,%d; player (%.2f, %.2f) rgb %d,%d,%d\n",
                s.time, s.ball_x, s.ball_y, ball.r, ball.g, ball.b, s.players[0].x, s.players[0].y, player.r,
                player.g, player.b);
    EXPECT_GT(ball.r, 230) << s.time;  // white
    EXPECT_GT(ball.g, 230) << s.time;
    EXPECT_GT(ball.b, 230) << s.time;
    EXPECT_GT(player.r, 200) << s.time;  // the left team's yellow
    EXPECT_GT(player.g, 170) << s.time;
    EXPECT_LT(player.b, 100) << s.time;
  }
}

TEST_F(Browser, PanelShowsTheRuleThatFiredThatCycle) {
  const auto fired = std::find_if(cycles_.begin(), cycles_.end(),
                                  [](const view::PlayerCycle& c) { return c.source == "rule"; });
  ASSERT_NE(fired, cycles_.end());
  ASSERT_EQ(run("--dump-dom", fired->cycle, "profile-dom", dir_.path() / "dom.html"), 0);
  const std::string dom = test_support::read_file(dir_.path() / "dom.html");
  char support[32];
  std::snprintf(support, sizeof support, "%.3f", fired->support);
  const std::string expected =
      "rule " + std::to_string(fired->rule) + " (" + fired->action + ") fired with support " + support;
  EXPECT_NE(dom.find(expected), std::string::npos) << expected << "\n"
                                                   << dom.substr(dom.find("id=\"why\""), 300);
  EXPECT_NE(dom.find("data-cycle=\"" + std::to_string(fired->cycle) + "\""), std::string::npos);
  EXPECT_NE(dom.find("data-drawn=\"200\""), std::string::npos);
  EXPECT_NE(dom.find("sent " + fired->commands), std::string::npos) << fired->commands;
}

}  // namespace
