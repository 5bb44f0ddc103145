// What teammates say to each other, in librcsc's say format, the one helios-base and most
// RoboCup 2D teams speak, so that their players and ours understand each other. A message is a
// run of parts, each a header character and its payload in a 74-character alphabet, within
// rcssserver's 10 characters a say:
//   b  ball position and velocity                       6 characters
//   p  pass: receiver, receive point, ball pos and vel  10
//   o  our offside line (their last defender), x >= 10  2
//   d  our defence line, x <= -10                       2
// Positions are global, in metres, with our goal at negative x; a part's precision is the
// format's (about 0.1 m in x, 0.13 m in y, ball_speed_max / 31 in speed).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rcss::say {

inline constexpr std::size_t kMaxMessage = 10;  // rcssserver's say_msg_size

struct Point {
  double x = 0, y = 0;
};
struct Ball {
  Point pos, vel;
};
struct Pass {
  int receiver = 0;  // uniform number, 1-11
  Point receive_point;
  Ball ball;
};

// Each part alone; none when librcsc would not say it either (a receiver outside 1-11, a line
// on the wrong side of +-10). Positions and speeds beyond the field or ball_speed_max are
// clamped, as librcsc clamps them.
std::string ball_part(const Ball& ball, double ball_speed_max);
std::optional<std::string> pass_part(const Pass& pass, double ball_speed_max);
std::optional<std::string> offside_line_part(double x);
std::optional<std::string> defense_line_part(double x);

// What one heard message says. Reading stops at an unknown header or a damaged part, as
// librcsc's does: the parts before it count.
struct Heard {
  std::optional<Ball> ball;  // from a ball part, or a pass part's ball
  std::optional<Pass> pass;
  std::optional<double> offside_line, defense_line;
  std::size_t understood = 0;  // characters read before it stopped
};
Heard decode(std::string_view message, double ball_speed_max);

}  // namespace rcss::say
