// The small body interface the skills are written against, so that one skill code serves both
// bodies (dependencies: brain <- skills <- {SimpleSoccer adapter, rcssserver player}): what a
// player perceives each cycle and the primitive commands it can issue, one per cycle.
#pragma once

#include <optional>

#include "brain/engine.hpp"

namespace skills {

struct Senses {
  brain::Percept percept;      // the ball and the goal the player attacks, relative to its facing
  bool ball_kickable = false;  // the ball is within kickable distance (seen or not)
  // Degrees off the body to kick at for the best shot (skills/shot.hpp), when the ball is
  // kickable and the goal known: the body works it out, as only it knows where opponents are.
  std::optional<double> shot_direction;
};

class Body {
 public:
  virtual ~Body() = default;
  // Whether dash and kick go in the direction given. When not (rcssserver's old dash, or
  // SimpleSoccer's RoboCup-emulation mode), a skill that must go some way turns first.
  virtual bool directional() const = 0;
  virtual void turn(double direction) = 0;                // degrees, + = right
  virtual void dash(double direction, double power) = 0;  // power in percent
  virtual void kick(double direction, double power) = 0;
};

}  // namespace skills
