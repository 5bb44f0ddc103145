// The task of issue 42 in both worlds: one attacker against a goalkeeper and 0 to N defenders, as
// Half Field Offense has it. Where episodes start, how many opponents there are and when the
// opponents have won the ball are the same on rcssserver (robocup/opponents.hpp: helios-base's
// players) and in SimpleSoccer (simplesoccer/opponents.hpp: hand-written controllers), so that
// the same seed starts the same attack in both.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brain/word_table.hpp"

namespace evaluation {

// Where episodes start: the player uniform over a rectangle of the field (rcssserver's metres,
// attacking the goal at x = 52.5), the ball as `ball` says.
struct StartRegion {
  enum class Ball { Centre, AtFeet, Loose };  // the centre spot, 0.6 m before the player, in the region
  double x_min = -51.5, x_max = -1, y_min = -33, y_max = 33;  // Table 8: the own half, a metre off its lines
  Ball ball = Ball::Centre;
};
inline constexpr brain::WordTable<StartRegion::Ball, 3> kStartBallWords{{"centre", "at_feet", "loose"}};

struct Placement {
  double x = 0, y = 0;                               // the player
  double ball_x = 0, ball_y = 0;                     // the ball
  std::vector<std::pair<double, double>> opponents;  // by uniform number from 1, the goalkeeper
};
// The start of an episode with seed `seed`. The goalkeeper starts on its goal line's middle 8 m,
// the defenders between the ball and their goal, within 15 m of the long axis.
Placement start_placement(std::uint64_t seed, const StartRegion& region = {}, int opponents = 0);

// How an episode ended, in either world (run folders' episodes.csv).
enum class EpisodeEnd { TargetGoals, BallOut, TimeUp, Idle, Caught, Lost, OutOfHalf };
inline constexpr brain::WordTable<EpisodeEnd, 7> kEpisodeEndWords{
    {"target_goals", "ball_out", "time_up", "idle", "caught", "lost", "out_of_half"}};
inline std::string_view word(EpisodeEnd e) { return kEpisodeEndWords.word(e); }

struct Opposition {
  StartRegion start;
  bool half_field = false;  // the ball back across the halfway line ends the episode
  int defenders = -1;       // -1: no opponents at all; else a goalkeeper and this many defenders
  int hold_cycles = 10;     // an opponent within kicking distance of the ball this long has won it
  std::string helios;       // rcssserver: helios-base's folder (tools/build-helios); empty: $HELIOS
  int count() const { return defenders < 0 ? 0 : defenders + 1; }
};

}  // namespace evaluation
