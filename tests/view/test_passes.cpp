// `trainer view --passes`: the passes a side said (librcsc's pass part, in the text log) against
// what the ball did in the game log, on a small match written here.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "rcss/say.hpp"
#include "support/error_of.hpp"
#include "view/passes.hpp"

namespace {

// The ball at (bx, 0) rolling at vx; left's 7 and 10 and right's 5 at their x, with their flags.
std::string show(int time, double bx, double vx, double l7, const char* f7, double l10, const char* f10,
                 double r5, const char* f5) {
  const auto n = [](double v) { return std::to_string(v); };
  return "(show " + std::to_string(time) + " ((b) " + n(bx) + " 0 " + n(vx) + " 0) ((l 7) 0 " + f7 + " " +
         n(l7) + " 0 0 0 0 0 (v h 120)) ((l 10) 0 " + f10 + " " + n(l10) + " 0 0 0 0 0 (v h 120)) ((r 5) 0 " +
         f5 + " " + n(r5) + " 3 0 0 180 0 (v h 120)))\n";
}

std::string said(int time, const std::string& who, double speed, double receive_x) {
  const auto part = rcss::say::pass_part({10, {receive_x, 0}, {{-9.5, 0}, {speed, 0}}}, 3.0);
  return std::to_string(time) + ",0\tRecv " + who + ": (kick 80 0)(say \"" + *part + "\")\n";
}

// Left's 7 passes twice to 10: at 1 the kick gives 2.0 as said and 10 plays the ball at 5; at 20
// it said 2.6, the kick gave 1.0, and right's 5 took the ball at 22, before it had rolled to the
// receive point. Right's ball part is not a pass; a pass said at a set play is not counted.
TEST(Passes, ThePassesSaidAgainstWhatTheBallDid) {
  const std::string rcg =
      "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + show(1, -9.5, 0, -10, "0x1", 5, "0x1", 30, "0x1") +
      show(2, -7.5, 1.88, -10, "0x3", 5, "0x1", 30, "0x1") +
      show(3, -5.6, 1.77, -10, "0x1", 5, "0x1", 30, "0x1") +
      show(4, -3.9, 1.66, -10, "0x1", 5, "0x1", 30, "0x1") +
      show(5, -2.3, 1.56, -10, "0x1", -2, "0x1", 30, "0x1") +
      show(6, -1, 0.5, -10, "0x1", -2, "0x3", 30, "0x1") +
      show(20, -9.5, 0, -10, "0x1", 5, "0x1", -7, "0x1") +
      show(21, -8.5, 0.94, -10, "0x3", 5, "0x1", -7, "0x1") +
      show(22, -7.6, 0.88, -10, "0x1", 5, "0x1", -7, "0x1") +
      show(23, -7, 0.2, -10, "0x1", 5, "0x1", -7, "0x1003") + "(playmode 30 kick_in_l)\n" +
      show(30, 0, 0, -10, "0x1", 5, "0x1", -7, "0x1") + show(31, 0, 0, -10, "0x1", 5, "0x1", -7, "0x1");
  const std::string rcl = said(1, "A_7", 2.0, -1) + said(20, "A_7", 2.6, 5) +
                          "20,0\tRecv B_5: (say \"bJ>ylsoC\")\n" + said(30, "A_7", 2.0, 5);
  const view::GameLog log = view::parse_rcg(rcg, "p.rcg");
  const auto audit = view::audit_passes(log, rcl, "p.rcl");
  const view::PassAudit& l = audit[0];
  EXPECT_EQ(l.said, 2);
  EXPECT_EQ(l.to_receiver, 1);
  EXPECT_EQ(l.to_opponent, 1);
  EXPECT_EQ(l.taken_on_way, 1);
  EXPECT_EQ(l.to_passer + l.to_mate + l.untouched, 0);
  EXPECT_EQ(audit[1].said, 0);
  EXPECT_EQ(l.by_speed[2].said, 1);  // 1.7-2.1
  EXPECT_NEAR(l.by_speed[2].given, 2.0, 0.01);
  EXPECT_EQ(l.by_speed[4].said, 1);  // 2.5 or more
  EXPECT_NEAR(l.by_speed[4].given, 1.0, 0.01);
  EXPECT_EQ(l.by_speed[4].taken, 1);
  // at the second kick right's 5 stood 45 degrees off 7's head, inside its 120-degree cone
  EXPECT_EQ(l.taker_in_view, (std::array<int, 4>{1, 0, 0, 0}));
  const std::string text = view::passes_text(log, audit);
  EXPECT_NE(
      text.find("left   A: passes said in play 2; next touch the receiver's 1, the passer's 0, another "
                "teammate's 0, the other side's 1 (1 before the ball reached the receive point), nobody's 0"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("the other side's taker last in the passer's view cone: at the kick 1, 2-10 cycles "
                      "before 0, 11-30 before 0, not in 30 cycles 0"),
            std::string::npos)
      << text;
  // 10 stood 6 m from the receive point (-1) at the first kick and 1 m when the ball got there;
  // the log has no show of the second's meeting
  ASSERT_EQ(l.receiver_at_kick.size(), 1u);
  EXPECT_NE(
      text.find(
          "the receiver from the receive point (median): 6.0 m at the kick, 1.0 m when the ball got there"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find(
          "said at 2.5 or more m a cycle: 1, the kick gave 1.00 on average, the other side's touch next "
          "after 1"),
      std::string::npos)
      << text;
  EXPECT_NE(test_support::error_of([&] {
              view::audit_passes(log, "x\tRecv A_7: (say \"p\")\n", "bad.rcl");
            }).find("bad.rcl:1: a say without its time"),
            std::string::npos);
}

// The right side says its places in its own frame (librcsc's: attacking toward +x), which the
// audit turns round: right's 5 at x = 10 passes to its 10 standing at the receive point, x = 2.
TEST(Passes, TheRightSidesPlacesAreTurnedRound) {
  const auto at = [](int time, double bx, double vx, const char* f5, const char* f10) {
    const auto n = [](double v) { return std::to_string(v); };
    return "(show " + std::to_string(time) + " ((b) " + n(bx) + " 0 " + n(vx) + " 0) ((r 5) 0 " + f5 +
           " 10 0 0 0 180 0) ((r 10) 0 " + f10 + " 2 0 0 0 0 0))\n";
  };
  std::string rcg = "ULG6\n(playmode 0 play_on)\n(team 0 A B 0 0)\n" + at(1, 9.5, 0, "0x1", "0x1");
  double x = 9.5, v = -1.5;
  for (int time = 2; time <= 8; ++time) {
    x += v / 0.94;
    rcg += at(time, x, v, time == 2 ? "0x3" : "0x1", time == 8 ? "0x3" : "0x1");
    v *= 0.94;
  }
  const auto part = rcss::say::pass_part({10, {-2, 0}, {{-9.5, 0}, {1.6, 0}}}, 3.0);  // its own frame
  const std::string rcl = "1,0\tRecv B_5: (kick 60 0)(say \"" + *part + "\")\n";
  const auto audit = view::audit_passes(view::parse_rcg(rcg, "r.rcg"), rcl, "r.rcl");
  EXPECT_EQ(audit[1].said, 1);
  EXPECT_EQ(audit[1].to_receiver, 1);
  ASSERT_EQ(audit[1].receiver_at_kick.size(), 1u);
  EXPECT_NEAR(audit[1].receiver_at_kick[0], 0, 0.1);  // 10 stands at the receive point
}

}  // namespace
