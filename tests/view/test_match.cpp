// The match summary of `trainer view --summary`, on a small game log written here: kicks and
// shots from the ball's velocity, set plays and catches from the referee's calls.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/error_of.hpp"
#include "support/gzip.hpp"
#include "support/scratch_dir.hpp"
#include "view/match.hpp"
#include "view/series.hpp"

namespace {

std::string show(int time, double bx, double by, double vx, double vy, double lx, double ly) {
  const auto n = [](double v) { return std::to_string(v); };
  return "(show " + std::to_string(time) + " ((b) " + n(bx) + " " + n(by) + " " + n(vx) + " " + n(vy) +
         ") ((l 10) 0 0x1 " + n(lx) + " " + n(ly) + " 0 0 0 0) ((r 1) 0 0x9 50 0 0 0 180 0))\n";
}

// A show on the x axis: the ball at `bx` rolling at `vx`, left's 10 at `lx` and right's 10 at `rx`.
std::string at(int time, double bx, double vx, double lx, double rx) {
  const auto n = [](double v) { return std::to_string(v); };
  return "(show " + std::to_string(time) + " ((b) " + n(bx) + " 0 " + n(vx) + " 0) ((l 10) 0 0x1 " + n(lx) +
         " 0 0 0 0 0) ((r 10) 0 0x1 " + n(rx) + " 0 0 0 180 0))\n";
}

// The kick-off kick (not toward the goal), play in the right half, a shot from 12 m, then a
// kick-in for the right that is not taken, a drop ball, and a catch by the right goalkeeper.
const std::string kLog =
    "ULG6\n(playmode 0 kick_off_l)\n(team 0 A B 0 0)\n(playmode 1 play_on)\n" + show(1, 0, 0, 0, 0, -0.5, 0) +
    show(2, 1, 0, 2.5, 0, -0.5, 0) + show(10, 40, 2, 0, 0, 39.5, 2) + show(11, 42.7, 2, 2.7, 0, 39.5, 2) +
    "(playmode 20 kick_in_r)\n(playmode 120 drop_ball)\n(playmode 121 play_on)\n" +
    show(121, -3, 0, 0, 0, -10, 0) + "(playmode 130 goalie_catch_ball_r)\n" +
    "(playmode 130 free_kick_r)\n(playmode 133 play_on)\n" + show(140, 5, 0, 0, 0, -10, 0);

TEST(Match, KicksShotsHalvesAndSetPlays) {
  const view::MatchSummary m = view::summarise(view::parse_rcg(kLog, "m.rcg"));
  EXPECT_EQ(m.team_l, "A");
  EXPECT_EQ(m.cycles, 140);
  EXPECT_EQ(m.side[0].kicks, 2);
  EXPECT_EQ(m.side[0].possessions, 1);  // the kick-off and the shot, with no kick of theirs between
  EXPECT_EQ(m.side[0].shots, 1);
  EXPECT_EQ(m.side[1].kicks, 0);
  EXPECT_EQ(m.side[1].catches, 1);
  EXPECT_EQ(m.ball_left_half, 1);   // show 121
  EXPECT_EQ(m.ball_right_half, 5);  // shows 1 (ball on the line counts right), 2, 10, 11, 140
  ASSERT_EQ(m.set_plays.size(), 3u);
  EXPECT_EQ(m.set_plays[0].mode, "kick_off_l");
  EXPECT_EQ(m.set_plays[0].cycles, 1);
  EXPECT_EQ(m.set_plays[1].mode, "kick_in_r");
  EXPECT_EQ(m.set_plays[1].taker, 'r');
  EXPECT_EQ(m.set_plays[1].cycles, 100);
  EXPECT_TRUE(m.set_plays[1].dropped);
  EXPECT_EQ(m.set_plays[2].mode, "free_kick_r");
  EXPECT_FALSE(m.set_plays[2].dropped);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("A 0 - 0 B after 140 cycles"), std::string::npos) << text;
  EXPECT_NE(text.find("left   kicks 2 in 1 possessions (2.0 a possession), shots 1"), std::string::npos)
      << text;
  EXPECT_NE(text.find("3 (2 taken, 1 dropped by the referee)"), std::string::npos) << text;
}

// A possession is a run of one side's kicks: left, right, left again makes two for the left, of a
// kick each.
TEST(Match, PossessionsChangeWithTheKickingSide) {
  const std::string log = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, 0, 0, -0.5, 20) +
                          at(2, 1, 1, -0.5, 20) + at(10, 19.5, 0, 5, 20) + at(11, 18.5, -1, 5, 20) +
                          at(20, 5.5, 0, 5, 20) + at(21, 6.5, 1, 5, 20);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "p.rcg"));
  EXPECT_EQ(m.side[0].kicks, 2);
  EXPECT_EQ(m.side[0].possessions, 2);
  EXPECT_EQ(m.side[1].kicks, 1);
  EXPECT_EQ(m.side[1].possessions, 1);
  EXPECT_EQ(view::figures(m, 'l').kicks_a_possession, 1);
  EXPECT_EQ(view::figures(m, 'r').kicks_a_possession, 1);
  EXPECT_EQ(view::figures(view::summarise(view::parse_rcg(kLog, "m.rcg")), 'l').kicks_a_possession, 2);
}

// After each set play: who touched the ball after the set play's own kick, and whether a goal
// came before the next set play. Left's kick-in is passed, right plays the ball and scores; left's
// kick-off after it is followed by nothing.
TEST(Match, WhatFollowsASetPlay) {
  const std::string log = "ULG6\n(playmode 0 kick_in_l)\n(team 0 A B 0 0)\n" + at(1, 0, 0, -0.5, 20) +
                          "(playmode 2 play_on)\n" + at(2, 1, 1, -0.5, 20) + at(10, 19.5, 0, 5, 20) +
                          at(11, 18.5, -1, 5, 20) + "(playmode 30 goal_r)\n(team 30 A B 0 1)\n" +
                          "(playmode 80 kick_off_l)\n" + at(80, 0, 0, -0.5, 20) + "(playmode 81 play_on)\n" +
                          at(81, 1, 1, -0.5, 20);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "f.rcg"));
  ASSERT_EQ(m.set_plays.size(), 2u);
  EXPECT_EQ(m.set_plays[0].next_touch, 'r');
  EXPECT_EQ(m.set_plays[0].goal, 'r');
  EXPECT_EQ(m.set_plays[1].next_touch, 0);
  EXPECT_EQ(m.set_plays[1].goal, 0);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   set plays 2: the other side's touch next after 1, its goal before the next set "
                      "play after 1"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("right  set plays 0:"), std::string::npos) << text;
  EXPECT_NE(text.find("0 kick_in_l (l) 2 cycles, next touch r, then a goal by r"), std::string::npos) << text;
}

// Shots by their distance from the goal, and which went in: left shoots from 12 m and scores,
// from 20 m and right's player kicks the ball before left's next goal, and from 30 m.
TEST(Match, ShotsByDistanceAndWhichWentIn) {
  const std::string log =
      "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, 40.5, 0, 40, -20) + at(2, 43, 2.5, 40, -20) +
      "(playmode 8 goal_l)\n(team 8 A B 1 0)\n(playmode 9 play_on)\n" + at(20, 32.5, 0, 32, -20) +
      at(21, 35, 2.5, 32, -20) + at(30, 45, 0, 32, 45.5) + at(31, 44, -1, 32, 45.5) +
      "(playmode 40 goal_l)\n(team 40 A B 2 0)\n(playmode 41 play_on)\n" + at(50, 22.5, 0, 22, -20) +
      at(51, 25, 2.7, 22, -20);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "s.rcg"));
  EXPECT_EQ(m.side[0].shots, 3);
  EXPECT_EQ(m.side[0].shots_from, (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(m.side[0].scored_from, (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(m.side[1].shots, 0);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   shots within 16 m of the goal 1 (1 scored), 16-25 m 1 (0), beyond 25 m 1 (0)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("right  shots within 16 m of the goal 0 (0 scored)"), std::string::npos) << text;
}

// A show with left's players 9 and 10 at x `l9` and `l10` (y 0) and right's 10 at `rx`.
std::string three(int time, double bx, double vx, double l9, double l10, double rx) {
  const auto n = [](double v) { return std::to_string(v); };
  return "(show " + std::to_string(time) + " ((b) " + n(bx) + " 0 " + n(vx) + " 0) ((l 9) 0 0x1 " + n(l9) +
         " 0 0 0 0 0) ((l 10) 0 0x1 " + n(l10) + " 0 0 0 0 0) ((r 10) 0 0x1 " + n(rx) + " 0 0 0 180 0))\n";
}

// Passes in play: left 10 kicks to left 9 (completed), 9 dribbles (the same player: no pass),
// then passes and right 10 plays the ball next (lost); right's kick is followed by a kick-in call.
TEST(Match, PassesInPlayAndHowManyATeammatePlayedNext) {
  const std::string log = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + three(1, 0, 0, 10, -0.5, 40) +
                          three(2, 1, 2, 10, -0.5, 40) + three(10, 10, 0, 9.5, -0.5, 40) +
                          three(11, 11, 1, 9.5, -0.5, 40) + three(20, 20, 0, 19.5, -0.5, 40) +
                          three(21, 21, 2, 19.5, -0.5, 40) + three(30, 40, 0, 19.5, -0.5, 40.5) +
                          three(31, 39, -2, 19.5, -0.5, 40.5) +
                          "(playmode 35 kick_in_l)\n(playmode 40 play_on)\n" +
                          three(50, 0, 0, 19.5, -3, 0.5) + three(51, -1, -2, 19.5, -3, 0.5);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "p.rcg"));
  ASSERT_EQ(m.side[0].kicks, 3);
  ASSERT_EQ(m.side[1].kicks, 2);
  EXPECT_EQ(m.side[0].passes, 2);
  EXPECT_EQ(m.side[0].passes_completed, 1);
  EXPECT_EQ(m.side[1].passes, 0);  // its first kick's next touch came after a call, its last has none
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   passes in play 2: completed 1 (50%)"), std::string::npos) << text;
  EXPECT_NE(text.find("right  passes in play 0: completed 0 (0%)"), std::string::npos) << text;
  // by the kicker's number: 10's pass went to 9, 9's to the other side
  EXPECT_EQ(m.side[0].passes_by[10], 1);
  EXPECT_EQ(m.side[0].passes_lost_by[10], 0);
  EXPECT_EQ(m.side[0].passes_by[9], 1);
  EXPECT_EQ(m.side[0].passes_lost_by[9], 1);
  EXPECT_NE(text.find("left   passes in play by number (the other side's touch next): 9: 1 (1) 10: 1 (0)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("right  passes in play by number (the other side's touch next):\n"), std::string::npos)
      << text;
}

// Passes by the third of the pitch they were made in, each side in its own coordinates: left
// kicks at -30 (its own third) and right plays the ball next there (x = 30 for right: its
// attacking third); left kicks at 0 (the middle) and right plays it next at 20 (x = -20 for
// right: its own third), and left plays it next.
TEST(Match, PassesLostByTheThirdTheyWereMadeIn) {
  const std::string log = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, -30, 0, -30.5, 20) +
                          at(2, -29, 1, -30.5, 20) + at(10, -30, 0, 0, -29.5) + at(11, -31, -1, 0, -29.5) +
                          at(20, 0, 0, -0.5, 20.5) + at(21, 1, 1, -0.5, 20.5) + at(30, 20, 0, 40, 20.5) +
                          at(31, 19, -1, 40, 20.5) + at(40, 40, 0, 39.5, 0) + at(41, 41, 1, 39.5, 0);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "t.rcg"));
  ASSERT_EQ(m.side[0].kicks, 3);
  ASSERT_EQ(m.side[1].kicks, 2);
  EXPECT_EQ(m.side[0].passes_from, (std::array<int, 3>{1, 1, 0}));
  EXPECT_EQ(m.side[0].passes_lost_from, (std::array<int, 3>{1, 1, 0}));
  EXPECT_EQ(m.side[1].passes_from, (std::array<int, 3>{1, 0, 1}));
  EXPECT_EQ(m.side[1].passes_lost_from, (std::array<int, 3>{1, 0, 1}));
  const std::string text = view::summary_text(m);
  EXPECT_NE(
      text.find("left   passes in play 2: completed 0 (0%); from its own third 1, the middle 1, the other "
                "side's 0, the other side's touch next after 1, 1, 0"),
      std::string::npos)
      << text;
}

// Who touches the ball next after a side's kicks in play in its own half: left kicks at -20 and
// again at -11 (kept), then right plays it (lost); right's kick at -5 is in left's half; left's
// kick at -30 is followed by a kick-in call before the next kick, and right's at 10 by no kick.
TEST(Match, WhoTouchesTheBallAfterAKickInItsOwnHalf) {
  const std::string log = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, -20, 0, -20.5, 20) +
                          at(2, -19, 1, -20.5, 20) + at(10, -11, 0, -11.5, 20) + at(11, -10, 1, -11.5, 20) +
                          at(20, -5, 0, -30, -4.5) + at(21, -6, -1, -30, -4.5) + at(40, -30, 0, -30.5, 20) +
                          at(41, -29, 1, -30.5, 20) + "(playmode 45 kick_in_r)\n(playmode 50 play_on)\n" +
                          at(60, 10, 0, -30, 10.5) + at(61, 9, -1, -30, 10.5);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "h.rcg"));
  ASSERT_EQ(m.side[0].kicks, 3);
  ASSERT_EQ(m.side[1].kicks, 2);
  EXPECT_EQ(m.side[0].own_half_kicks, 2);
  EXPECT_EQ(m.side[0].own_half_kept, 1);
  EXPECT_EQ(m.side[1].own_half_kicks, 0);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   kicks in play in its own half 2: its own touch next after 1 (50%)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("right  kicks in play in its own half 0: its own touch next after 0 (0%)"),
            std::string::npos)
      << text;
}

// How long each side had the ball: from its kick until the other side's, and not across a
// referee call. Left kicks at 2 and has the ball at 3-5; right kicks at 5; the kick-in at 6
// ends that, and nobody has kicked since play went on again at 8.
TEST(Match, HowLongEachSideHadTheBall) {
  const std::string log =
      "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, -20, 0, -20.5, 20) + at(2, -19, 1, -20.5, 20) +
      at(3, -18.06, 0.94, -20.5, 20) + at(4, -17.18, 0.8836, -20.5, -16.8) + at(5, -17.5, -1, -20.5, -16.8) +
      "(playmode 6 kick_in_l)\n" + at(6, -18.44, -0.94, -20.5, -16.8) + "(playmode 8 play_on)\n" +
      at(8, -19.27, -0.8836, -29.5, -16.8) + at(9, -20.1, -0.8306, -29.5, -16.8);
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "h.rcg"));
  ASSERT_EQ(m.side[0].kicks, 1);
  ASSERT_EQ(m.side[1].kicks, 1);
  EXPECT_EQ(m.side[0].held, 3);
  EXPECT_EQ(m.side[1].held, 0);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   had the ball (its kick last) 3 play-on cycles (43%)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("right  had the ball (its kick last) 0 play-on cycles (0%)"), std::string::npos)
      << text;
}

// Kicks in play that another player's kick, tackle or catch met in the same cycle (rcssserver adds
// them up), from the players' flags in the show after the kick: left's 10 kicks at 2 as right's
// 10 tackles (a contest, left's kick next), at 11 with left's 9 kicking too, at 21 alone (right's
// 10 still held after its tackle, left's 9 with a kick that missed the ball).
TEST(Match, KicksMetByAnotherPlayersInTheSameCycle) {
  const auto cycle = [](int time, double bx, double vx, double x, const char* l10, const char* l9,
                        const char* r10) {
    const auto n = [](double v) { return std::to_string(v); };
    return "(show " + std::to_string(time) + " ((b) " + n(bx) + " 0 " + n(vx) + " 0) ((l 9) 0 " + l9 + " " +
           n(x + 0.5) + " 0.5 0 0 0 0) ((l 10) 0 " + l10 + " " + n(x - 0.5) + " 0 0 0 0 0) ((r 10) 0 " + r10 +
           " " + n(x + 0.5) + " -0.5 0 0 180 0))\n";
  };
  const std::string log =
      "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + cycle(1, -20, 0, -20, "0x1", "0x1", "0x1") +
      cycle(2, -18, 1.88, -20, "0x3", "0x1", "0x1001") + cycle(10, 0, 0, 0, "0x1", "0x1", "0x1") +
      cycle(11, 2, 1.88, 0, "0x3", "0x3", "0x1") + cycle(20, 10, 0, 10, "0x1", "0x1", "0x1001") +
      cycle(21, 12, 1.88, 10, "0x3", "0x7", "0x1001");
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "k.rcg"));
  EXPECT_EQ(m.side[0].kicks_in_play, 3);
  EXPECT_EQ(m.side[0].kicks_with_mate, 1);
  EXPECT_EQ(m.side[0].kicks_with_opponent, 1);
  EXPECT_EQ(m.side[1].kicks_in_play, 0);
  EXPECT_EQ(m.contests, 1);
  EXPECT_EQ(m.contests_next[0], 1);
  EXPECT_EQ(m.contests_next[1], 0);
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   kicks in play 3: another player's kick, tackle or catch in the same cycle, a "
                      "teammate's 1, an opponent's 1"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("contests in play (both sides touched the ball in one cycle) 1: the next kick left's 1, "
                "right's 0"),
      std::string::npos)
      << text;
}

// Fouls called (the offender is named in the call) and the players shown a card, whose flag
// stays in every later show: left's 9 booked, right's 10 sent off.
TEST(Match, FoulsCalledAndCardsShown) {
  const auto show = [](int time, const char* l9, const char* r10) {
    return "(show " + std::to_string(time) + " ((b) 0 0 0 0) ((l 9) 0 " + l9 + " -5 0 0 0 0 0) ((r 10) 0 " +
           r10 + " 5 0 0 0 180 0))\n";
  };
  const std::string log = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + show(1, "0x1", "0x1") +
                          show(2, "0x40001", "0x1") + show(3, "0x40001", "0xc0001");
  const std::string rcl =
      "0,0\t(referee play_on)\n2,0\t(referee foul_charge_l)\n3,0\t(referee foul_push_r)\n4,0\t(referee "
      "foul_charge_l)\n";
  const std::vector<view::RefereeRecord> calls = view::parse_rcl_referee(rcl, "f.rcl");
  const view::MatchSummary m = view::summarise(view::parse_rcg(log, "f.rcg"), &calls);
  EXPECT_EQ(m.side[0].fouls, 2);
  EXPECT_EQ(m.side[1].fouls, 1);
  EXPECT_EQ(m.side[0].yellow_cards, 1);
  EXPECT_EQ(m.side[0].red_cards, 0);
  EXPECT_EQ(m.side[1].yellow_cards, 0);  // its yellow became a red
  EXPECT_EQ(m.side[1].red_cards, 1);
  ASSERT_EQ(m.set_plays.size(), 3u);
  EXPECT_EQ(m.set_plays[0].taker, 'r');  // a foul of the left team: the right's free kick
  const std::string text = view::summary_text(m);
  EXPECT_NE(text.find("left   fouls called against it 2; players shown a card: yellow 1, red 0"),
            std::string::npos)
      << text;
  EXPECT_EQ(view::figures(m, 'r').cards, 1);
  EXPECT_EQ(view::figures(m, 'l').fouls, 2);
}

TEST(Match, TheTextLogsCallsReplaceThePlaymodeRecords) {
  // an offside of the left team is a free kick for the right; the .rcg has no record of it
  const std::string rcl =
      "0,0\t(referee kick_off_l)\n0,0\tRecv A_10: (kick 100 0)\n0,0\t(referee play_on)\n"
      "50,0\t(referee offside_l)\n52,0\t(referee play_on)\n";
  const std::vector<view::RefereeRecord> calls = view::parse_rcl_referee(rcl, "m.rcl");
  ASSERT_EQ(calls.size(), 4u);
  const view::MatchSummary m = view::summarise(view::parse_rcg(kLog, "m.rcg"), &calls);
  ASSERT_EQ(m.set_plays.size(), 2u);
  EXPECT_EQ(m.set_plays[0].cycles, 0);
  EXPECT_EQ(m.set_plays[1].mode, "offside_l");
  EXPECT_EQ(m.set_plays[1].taker, 'r');
  EXPECT_EQ(m.set_plays[1].cycles, 2);
  EXPECT_EQ(m.side[1].catches, 0);
  EXPECT_NE(test_support::error_of([] {
              view::parse_rcl_referee("1,0\tRecv\n7\t(referee play_on\n", "x.rcl");
            }).find("x.rcl:2:"),
            std::string::npos);
}

// With rcssserver's log compression on, GAME.rcg.gz and GAME.rcl.gz: `trainer view --summary`
// finds the text log beside the game log, plain or compressed, and summarises as from plain files.
TEST(Match, GzippedLogsSummariseAsPlainOnes) {
  const std::string rcl =
      "0,0\t(referee kick_off_l)\n0,0\t(referee play_on)\n50,0\t(referee offside_l)\n52,0\t(referee "
      "play_on)\n";
  const test_support::ScratchDir dir("match-gz");
  const auto write = [&](const char* name, const std::string& bytes) {
    std::ofstream(dir.path() / name, std::ios::binary) << bytes;
    return (dir.path() / name).string();
  };
  const std::string rcg = write("plain.rcg", kLog), rcg_gz = write("gz.rcg.gz", test_support::gzipped(kLog));
  write("plain.rcl", rcl);
  write("gz.rcl.gz", test_support::gzipped(rcl));
  EXPECT_EQ(view::text_log_beside(rcg), (dir.path() / "plain.rcl").string());
  EXPECT_EQ(view::text_log_beside(rcg_gz), (dir.path() / "gz.rcl.gz").string());
  EXPECT_EQ(view::text_log_beside(write("alone.rcg", kLog)), "");
  const std::vector<view::RefereeRecord> plain_calls = view::load_rcl_referee(view::text_log_beside(rcg));
  const std::vector<view::RefereeRecord> gz_calls = view::load_rcl_referee(view::text_log_beside(rcg_gz));
  EXPECT_EQ(gz_calls, plain_calls);
  ASSERT_EQ(plain_calls.size(), 4u);
  EXPECT_EQ(view::summary_text(view::summarise(view::load_rcg(rcg_gz), &gz_calls)),
            view::summary_text(view::summarise(view::load_rcg(rcg), &plain_calls)));
  // A compressed game log with a plain text log beside it, and the other way round.
  write("mixed.rcg.gz", test_support::gzipped(kLog));
  write("mixed.rcl", rcl);
  EXPECT_EQ(view::text_log_beside((dir.path() / "mixed.rcg.gz").string()),
            (dir.path() / "mixed.rcl").string());
  write("other.rcg", kLog);
  write("other.rcl.gz", test_support::gzipped(rcl));
  EXPECT_EQ(view::text_log_beside((dir.path() / "other.rcg").string()),
            (dir.path() / "other.rcl.gz").string());
  // A damaged compressed text log is an error naming it.
  const std::string cut = write("cut.rcl.gz", test_support::gzipped(rcl).substr(0, 20));
  EXPECT_NE(
      test_support::error_of([&] { view::load_rcl_referee(cut); }).find(cut + ": truncated gzip stream"),
      std::string::npos);
}

}  // namespace

namespace {

// A game log's team names are untrusted text: the summary shows their control characters
// escaped, so a name cannot drive the terminal that prints it.
TEST(Match, TeamNamesReachTheTerminalEscaped) {
  view::MatchSummary m;
  m.team_l = "Evil\x1b[2J";
  m.team_r = "Bell\a";
  const std::string text = view::summary_text(m);
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_EQ(text.find('\a'), std::string::npos) << text;
  EXPECT_EQ(text.rfind("Evil\\x1b[2J 0 - 0 Bell\\x07 after", 0), 0u) << text;
}

}  // namespace

namespace {

// The text log is validated before its calls replace the game log's: times out of order or out
// of range and lines of another kind are errors naming the text log's file and line.
TEST(Match, ATextLogIsValidatedAndItsErrorsNameIt) {
  const auto error = [](const std::string& rcl) {
    return test_support::error_of([&] { view::parse_rcl_referee(rcl, "m.rcl"); });
  };
  // rcssserver 19's own order at half time (a capture): the call stamped 3001, then commands of 3000
  EXPECT_EQ(
      error("3000,0\tRecv A_2: (turn 1)\n3001,0\t(referee half_time)\n3000,0\tRecv A_3: (move -11 4)\n"), "");
  EXPECT_NE(
      error("3001,0\t(referee half_time)\n2999,0\tRecv A_3: (dash 9)\n").find("m.rcl:2: time 2999 before"),
      std::string::npos);
  EXPECT_NE(error("50,0\t(referee offside_l)\n40,0\t(referee play_on)\n").find("m.rcl:2: time 40 before"),
            std::string::npos);
  EXPECT_NE(error("2147483647,0\t(referee play_on)\n").find("m.rcl:1: time 2147483647 out of range"),
            std::string::npos);
  EXPECT_NE(error("99999999999,0\t(referee play_on)\n").find("m.rcl:1: not a text-log line"),
            std::string::npos);
  EXPECT_NE(error("-5,0\t(referee play_on)\n").find("m.rcl:1: time -5 out of range"), std::string::npos);
  EXPECT_NE(error(std::string("\x8b\x01 random \xff bytes\n", 18)).find("m.rcl:1: not a text-log line"),
            std::string::npos);
  EXPECT_NE(error("1,0\t(referee play\x1b[2J)\n").find("m.rcl:1: a referee line"), std::string::npos);
  EXPECT_EQ(
      view::parse_rcl_referee("0,0\t(referee kick_off_l)\n\n3,1\tRecv A_1: (dash 50)\n", "m.rcl").size(), 1u);
}

}  // namespace
