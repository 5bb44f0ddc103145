// The say codec against librcsc itself: librcsc_say.tsv holds messages that librcsc encoded from
// seeded random values and what librcsc decodes from them (tools/librcsc-say/make-fixture
// regenerates it). Ours must write the same characters and read back the same numbers, to the
// last bit, so that helios-base players and ours understand each other.
#include "rcss/say.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rcss/messages.hpp"
#include "rcss/world.hpp"
#include "support/source_path.hpp"

namespace {

using namespace rcss::say;
constexpr double kBallSpeedMax = 3.0;  // rcssserver 19's ball_speed_max, as librcsc defaults

std::vector<std::vector<std::string>> fixture() {
  std::ifstream in(test_support::source_path("tests/rcss/librcsc_say.tsv"));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, '\t');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}
double num(const std::string& s) { return std::stod(s); }

TEST(Say, BallAndPassPartsAreLibrcscsToTheLastBit) {
  int balls = 0, passes = 0;
  for (const auto& r : fixture()) {
    if (r[0] == "ball") {
      const std::string m = ball_part({{num(r[1]), num(r[2])}, {num(r[3]), num(r[4])}}, kBallSpeedMax);
      EXPECT_EQ(m, r[5]);
      const Heard h = decode(r[5], kBallSpeedMax);
      ASSERT_TRUE(h.ball) << r[5];
      EXPECT_EQ(h.understood, 6u);
      EXPECT_EQ(h.ball->pos.x, num(r[6])) << r[5];
      EXPECT_EQ(h.ball->pos.y, num(r[7])) << r[5];
      EXPECT_EQ(h.ball->vel.x, num(r[8])) << r[5];
      EXPECT_EQ(h.ball->vel.y, num(r[9])) << r[5];
      ++balls;
    } else if (r[0] == "pass") {
      const Pass p{std::stoi(r[1]), {num(r[2]), num(r[3])}, {{num(r[4]), num(r[5])}, {num(r[6]), num(r[7])}}};
      EXPECT_EQ(pass_part(p, kBallSpeedMax), std::optional<std::string>(r[8]));
      const Heard h = decode(r[8], kBallSpeedMax);
      ASSERT_TRUE(h.pass) << r[8];
      EXPECT_EQ(h.pass->receiver, std::stoi(r[9]));
      EXPECT_EQ(h.pass->receive_point.x, num(r[10])) << r[8];
      EXPECT_EQ(h.pass->receive_point.y, num(r[11])) << r[8];
      EXPECT_EQ(h.pass->ball.pos.x, num(r[12])) << r[8];
      EXPECT_EQ(h.pass->ball.pos.y, num(r[13])) << r[8];
      EXPECT_EQ(h.pass->ball.vel.x, num(r[14])) << r[8];
      EXPECT_EQ(h.pass->ball.vel.y, num(r[15])) << r[8];
      ASSERT_TRUE(h.ball);  // a pass says where the ball is, too
      EXPECT_EQ(h.ball->pos.x, h.pass->ball.pos.x);
      ++passes;
    }
  }
  EXPECT_EQ(balls, 200);
  EXPECT_EQ(passes, 200);
}

TEST(Say, LinePartsAreLibrcscsAndRefusedWhereItRefuses) {
  int lines = 0, refused = 0;
  for (const auto& r : fixture()) {
    if (r[0] != "offside" && r[0] != "defense") continue;
    const bool offside = r[0] == "offside";
    const auto part = offside ? offside_line_part(num(r[1])) : defense_line_part(num(r[1]));
    if (r[2] == "-") {
      EXPECT_FALSE(part) << r[1];
      ++refused;
      continue;
    }
    EXPECT_EQ(part, std::optional<std::string>(r[2]));
    const Heard h = decode(r[2], kBallSpeedMax);
    const auto& line = offside ? h.offside_line : h.defense_line;
    ASSERT_TRUE(line) << r[2];
    EXPECT_EQ(*line, num(r[3])) << r[2];
    ++lines;
  }
  EXPECT_GT(lines, 350);
  EXPECT_GT(refused, 0);  // the fixture holds lines on the wrong side of +-10
}

// Parts share a say: ball and offside line fit in 8 of its 10 characters.
TEST(Say, PartsComposeAndReadingStopsWhereTheMessageStopsMakingSense) {
  const std::string m = ball_part({{10, -5}, {1, 0.5}}, kBallSpeedMax) + *offside_line_part(30);
  ASSERT_LE(m.size(), kMaxMessage);
  Heard h = decode(m, kBallSpeedMax);
  ASSERT_TRUE(h.ball);
  ASSERT_TRUE(h.offside_line);
  EXPECT_NEAR(h.ball->pos.x, 10, 0.06);
  EXPECT_NEAR(h.ball->pos.y, -5, 0.07);
  EXPECT_NEAR(h.ball->vel.x, 1, 0.05);
  EXPECT_NEAR(*h.offside_line, 30, 0.3);
  EXPECT_EQ(h.understood, m.size());

  h = decode(*offside_line_part(30) + "zzz", kBallSpeedMax);  // an unknown header ends it
  EXPECT_TRUE(h.offside_line);
  EXPECT_EQ(h.understood, 2u);
  h = decode("b12", kBallSpeedMax);  // cut short
  EXPECT_FALSE(h.ball);
  EXPECT_EQ(h.understood, 0u);
  h = decode("b\"\"\"\"\"", kBallSpeedMax);  // outside the alphabet
  EXPECT_FALSE(h.ball);
  EXPECT_FALSE(pass_part({0, {}, {}}, kBallSpeedMax));
  EXPECT_FALSE(pass_part({12, {}, {}}, kBallSpeedMax));
  EXPECT_EQ(decode("hello", kBallSpeedMax).understood, 0u);  // what the thesis player says
}

}  // namespace

namespace {

std::string quiet_sense_body(int time) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) "
         "(turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
}

// A player of side `side` that has never seen the ball hears teammate 7 say one, in its team's
// frame (own goal at negative x); the world model keeps it in the server's.
rcss::WorldModel hearing(const std::string& side, const std::string& heard) {
  rcss::Decoder d;
  rcss::WorldModel w;
  w.apply(d.decode("(init " + side + " 2 play_on)"));
  w.apply(d.decode(quiet_sense_body(10)));
  w.apply(d.decode(heard));
  return w;
}

TEST(Say, ATeammatesBallStandsInForOneNotSeenSince) {
  const std::string part = ball_part({{20, -10}, {1.5, 0.5}}, kBallSpeedMax);
  const Heard said = decode(part, kBallSpeedMax);
  const rcss::WorldModel left = hearing("l", "(hear 10 30 our 7 \"" + part + "\")");
  ASSERT_TRUE(left.ball().known);
  EXPECT_EQ(left.ball().heard_from, 7);
  EXPECT_EQ(left.ball_age(), 1);  // said the cycle before
  EXPECT_DOUBLE_EQ(left.ball().x, said.ball->pos.x);
  EXPECT_DOUBLE_EQ(left.ball().vy, said.ball->vel.y);
  const auto now = left.ball_now();
  ASSERT_TRUE(now);
  EXPECT_DOUBLE_EQ(now->x, said.ball->pos.x + said.ball->vel.x);  // rolled on one cycle
  const rcss::WorldModel right = hearing("r", "(hear 10 30 our 7 \"" + part + "\")");
  EXPECT_DOUBLE_EQ(right.ball().x, -said.ball->pos.x);
  EXPECT_DOUBLE_EQ(right.ball().y, -said.ball->pos.y);
  EXPECT_DOUBLE_EQ(right.ball().vx, -said.ball->vel.x);
  // Opponents' says, our own and a thesis player's words are not a teammate's ball.
  EXPECT_FALSE(hearing("l", "(hear 10 30 opp \"" + part + "\")").ball().known);
  EXPECT_FALSE(hearing("l", "(hear 10 self \"" + part + "\")").ball().known);
  EXPECT_FALSE(hearing("l", "(hear 10 30 our 7 \"hello\")").ball().known);
}

}  // namespace
