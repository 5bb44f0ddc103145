// The skills' body and senses over one SimpleSoccer player: what the fuzzy player acts through
// in every SimpleSoccer game of the trainer.
#pragma once

#include <array>
#include <cmath>
#include <span>

#include "simplesoccer/game.hpp"
#include "skills/body.hpp"
#include "skills/shot.hpp"

namespace evaluation {

// The Shoot skill's aim for the player of `v` (skills/shot.hpp), with the opponents it sees, in
// this world's units: cells, ticks, a runner's cell a tick.
inline double shot_direction(const simplesoccer::Game& game, const simplesoccer::View& v, double reach) {
  namespace ss = simplesoccer;
  const ss::Config& c = game.config();
  std::array<skills::Point, ss::kMaxPlayers> opponents;
  std::size_t n = 0;
  for (const ss::SeenPlayer& p : v.players())
    if (p.team != v.team) opponents[n++] = {static_cast<double>(p.cell.x), static_cast<double>(p.cell.y)};
  if (n == 0) return v.attacked_goal().direction;  // nobody in the way: the middle, as KickTowardGoal
  const ss::Cell ball = game.ball(), goal = c.goal_cell(v.attacking);
  const double dy = c.centre_y();
  const skills::Aim aim = skills::best_aim(
      {static_cast<double>(ball.x), ball.y - dy}, goal.x, skills::kAimWidth * c.goal_width / 2, 9,
      std::span<const skills::Point>(opponents.data(), n), {c.kick_speed_at_full_power, c.ball_decay, reach},
      [](int cycles) { return static_cast<double>(cycles); });
  const double to = std::atan2(aim.at.y + dy - v.self.y, aim.at.x - v.self.x) * ss::kRadToDeg;
  return ss::normalize_degrees(to - v.facing);
}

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

// What player `id` senses; `reach` is how near an opponent must come to take a shot (the
// goalkeeper's catch reach: the widest of the opponents').
inline skills::Senses senses(const simplesoccer::Game& game, int id, double reach = 1) {
  const simplesoccer::View& v = game.view(id);
  skills::Senses s;
  s.percept.ball_visible = v.ball.visible;
  s.percept.ball_distance = v.ball.distance;
  s.percept.ball_direction = v.ball.direction;
  const simplesoccer::Seen& goal = v.attacked_goal();
  s.percept.goal_visible = goal.visible;
  s.percept.goal_distance = goal.distance;
  s.percept.goal_direction = goal.direction;
  for (const simplesoccer::SeenPlayer& o : v.players())  // the nearest opponent it sees
    if (o.team != v.team && (!s.percept.opponent_visible || o.distance < s.percept.opponent_distance)) {
      s.percept.opponent_visible = true;
      s.percept.opponent_distance = o.distance;
      s.percept.opponent_direction = o.direction;
    }
  s.ball_kickable = v.ball_kickable;
  if (s.ball_kickable && goal.visible) s.shot_direction = shot_direction(game, v, reach);
  return s;
}

}  // namespace evaluation
