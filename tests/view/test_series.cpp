// Series of matches: Welch's test against values mpmath computes (its regularised incomplete
// beta), and `trainer matches` on two folders of real game logs played here.
#include "view/series.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rcss/say.hpp"
#include "support/error_of.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fsys = std::filesystem;

TEST(Series, WelchsTestMatchesAReferenceImplementation) {
  struct Case {
    std::vector<double> a, b;
    double t, df, p;
  };
  // t, df and p from mpmath 1.3 (betainc(df/2, 1/2, 0, df/(df+t^2), regularized=True))
  const Case cases[] = {
      {{1, 2, 3, 4, 5}, {2, 4, 6, 8, 10}, -1.8973665961010275, 5.882352941176471, 0.10753119493062728},
      {{0, 1, 0, 2, 1, 0, 0, 3, 1, 0},
       {1, 2, 0, 3, 2, 1, 4, 2, 1, 2},
       -2.0604084592303353,
       17.84121383203952,
       0.054249584983378486},
      {{8, 9, 7, 10, 9, 8, 11, 7, 9, 8, 10, 9},
       {6, 7, 5, 8, 6, 9, 7, 6, 5, 7},
       4.0407676313511685,
       18.982853049422534,
       0.0006991529680938663}};
  for (const Case& c : cases) {
    const view::Welch w = view::welch(c.a, c.b);
    EXPECT_NEAR(w.t, c.t, 1e-12);
    EXPECT_NEAR(w.df, c.df, 1e-9);
    EXPECT_NEAR(w.p, c.p, 1e-10);
  }
  EXPECT_EQ(view::welch({1}, {2, 3}).p, 1);           // too few to test
  EXPECT_EQ(view::welch({2, 2, 2}, {2, 2, 2}).p, 1);  // no spread at all
  const view::SampleStats s = view::describe({1, 2, 3, 6});
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_NEAR(s.standard_error, 1.0801234497346435, 1e-12);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 6);
}

// A game log of `goals_l` to `goals_r` with one left kick in play on and the ball in the right half.
std::string game(int goals_l, int goals_r) {
  return "ULG6\n(playmode 0 play_on)\n(team 0 A B " + std::to_string(goals_l) + " " +
         std::to_string(goals_r) +
         ")\n(show 1 ((b) 10 0 0 0) ((l 10) 0 0x1 9.5 0 0 0 0 0) ((r 10) 0 0x1 40 0 0 0 180 0))\n"
         "(show 2 ((b) 11 0 2 0) ((l 10) 0 0x1 9.5 0 0 0 0 0) ((r 10) 0 0x1 40 0 0 0 180 0))\n";
}

TEST(Series, MatchFoldersAreReadInTheirNumbersOrderAndComparedFromOneSide) {
  const test_support::ScratchDir dir("fs-series");
  const auto write = [&](const std::string& series, const std::string& match, int l, int r) {
    fsys::create_directories(dir.path() / series / match);
    std::ofstream(dir.path() / series / match / "game.rcg") << game(l, r);
  };
  write("before", "1", 0, 3);
  write("before", "2", 1, 5);
  write("before", "10", 0, 4);
  write("after", "1", 2, 1);
  write("after", "2", 1, 1);
  // the text log beside one of them: left's 10 says a pass as it kicks at 1
  const auto part = rcss::say::pass_part({9, {20, 0}, {{10, 0}, {2, 0}}}, 3.0);
  std::ofstream(dir.path() / "after" / "1" / "game.rcl")
      << "1,0\tRecv A_10: (kick 70 0)(say \"" << *part << "\")\n";
  fsys::create_directories(dir.path() / "before" / "3");  // not played yet: no game log
  fsys::create_directories(dir.path() / "before" / "4");  // being played: rcssserver's log so far
  std::ofstream(dir.path() / "before" / "4" / "incomplete.rcg") << "ULG6\n";
  const auto before = view::load_series((dir.path() / "before").string());
  ASSERT_EQ(before.size(), 3u);
  EXPECT_EQ(before[2].side[1].goals, 4);  // 10 after 2
  const view::MatchFigures f = view::figures(before[1], 'r');
  EXPECT_EQ(f.goals_for, 5);
  EXPECT_EQ(f.goals_against, 1);
  EXPECT_EQ(f.territory, 0);  // the ball stayed at x > 0: in the right team's own half
  const std::string table = view::series_table({before, view::load_series((dir.path() / "after").string())},
                                               {"before", "after"}, 'l');
  EXPECT_NE(table.find("| before (3 matches) | after (2 matches) | difference | Welch t, df, p |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| goals for | 0.33 ± 0.33 (0.00-1.00) | 1.50 ± 0.50 (1.00-2.00) | 1.17 |"),
            std::string::npos)
      << table;
  EXPECT_NE(
      table.find("| shots for | 0.00 ± 0.00 (0.00-0.00) | 0.00 ± 0.00 (0.00-0.00) | 0.00 | - (no spread) |"),
      std::string::npos)
      << table;
  EXPECT_NE(table.find("| passes said (librcsc's pass part) | 0.0 ± 0.0 (0.0-0.0) | 0.5 ± 0.5 (0.0-1.0) |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| kicks a possession |"), std::string::npos) << table;
  EXPECT_NE(table.find("| of them, the receiver's touch next (%) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| kicks in play met by a teammate's (%) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| kicks in play met by an opponent's (%) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| contests in play (both sides touched the ball in one cycle) |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| passes lost in our third (the other side's touch next) |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| fouls called against us |"), std::string::npos) << table;
  EXPECT_NE(table.find("| our players shown a card |"), std::string::npos) << table;
  EXPECT_NE(test_support::error_of([&] {
              view::load_series((dir.path() / "nothing").string());
            }).find("not a folder of matches"),
            std::string::npos);
  fsys::create_directories(dir.path() / "empty" / "1");
  EXPECT_NE(test_support::error_of([&] {
              view::load_series((dir.path() / "empty").string());
            }).find("holds no match folder with a game log"),
            std::string::npos);
}

}  // namespace

// Where a side loses the ball: its passes from each third that the other side played next, from
// that side's view.
TEST(Series, PassesLostByThirdFromEachSidesView) {
  view::MatchSummary m;
  m.side[1].passes_from = {4, 2, 0};
  m.side[1].passes_lost_from = {1, 2, 0};
  const view::MatchFigures right = view::figures(m, 'r');
  EXPECT_DOUBLE_EQ(right.lost_own_third, 1);
  EXPECT_DOUBLE_EQ(right.lost_middle, 2);
  EXPECT_DOUBLE_EQ(right.lost_their_third, 0);
  EXPECT_DOUBLE_EQ(view::figures(m, 'l').lost_middle, 0);
}
