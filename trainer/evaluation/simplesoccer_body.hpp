// The skills' body and senses over one SimpleSoccer player: what the fuzzy player acts through
// in every SimpleSoccer game of the trainer.
#pragma once

#include "simplesoccer/game.hpp"
#include "skills/body.hpp"

namespace evaluation {

class SimpleSoccerBody : public skills::Body {
 public:
  SimpleSoccerBody(simplesoccer::Game& game, int id) : game_(game), id_(id) {}
  bool directional() const override { return !game_.config().robocup_emulation; }
  void turn(double d) override { game_.command(id_, simplesoccer::Command::turn(d)); }
  void dash(double d, double p) override { game_.command(id_, simplesoccer::Command::dash(d, p)); }
  void kick(double d, double p) override { game_.command(id_, simplesoccer::Command::kick(d, p)); }

 private:
  simplesoccer::Game& game_;
  int id_;
};

inline skills::Senses senses(const simplesoccer::View& v) {
  skills::Senses s;
  s.percept.ball_visible = v.ball.visible;
  s.percept.ball_distance = v.ball.distance;
  s.percept.ball_direction = v.ball.direction;
  const simplesoccer::Seen& goal = v.attacked_goal();
  s.percept.goal_visible = goal.visible;
  s.percept.goal_distance = goal.distance;
  s.percept.goal_direction = goal.direction;
  s.ball_kickable = v.ball_kickable;
  return s;
}

}  // namespace evaluation
