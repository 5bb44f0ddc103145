#include "simplesoccer/opponents.hpp"

#include <algorithm>
#include <cmath>

namespace simplesoccer {
namespace {

// rcssserver's penalty area, 16.5 m deep and 40.32 m wide, in cells of this field (105 x 68 m).
bool in_penalty_area(const Config& c, Cell cell, Side end) {
  const double depth = 16.5 * c.length / 105.0, half_width = 20.16 * c.width / 68.0;
  const double from_line = end == Side::East ? c.length - 1 - cell.x : cell.x;
  return from_line <= depth && std::abs(cell.y - c.centre_y()) <= half_width;
}

// Whether another player stands in the next cell from `self` in absolute direction `dir`.
bool blocked(const Game& game, int p, Cell self, double dir) {
  const Cell next{self.x + round_to_int(std::cos(dir * kDegToRad)),
                  self.y + round_to_int(std::sin(dir * kDegToRad))};
  for (int q = 0; q < game.player_count(); ++q)
    if (q != p && game.player_cell(q) == next) return true;
  return false;
}

// Turns toward `target`, then dashes at it, around a player in the way; stands when there.
Command go_to(const Game& game, int p, Cell target, double power) {
  const Cell self = game.player_cell(p);
  if (self == target) return Command::none();
  double heading = direction_to(self, target);
  if (blocked(game, p, self, heading)) heading += blocked(game, p, self, heading + 45) ? -45 : 45;
  const double dir = normalize_degrees(heading - game.facing(p));
  return std::abs(dir) > 20 ? Command::turn(dir) : Command::dash(0, power);
}

}  // namespace

Command keeper_command(const Game& game, int keeper, const OpponentParams& params,
                       std::span<const Cell> ball_path) {
  const Config& c = game.config();
  // A shot: where the ball passes that the keeper gets to first, running a cell a tick at full power.
  const double speed = params.keeper_power / 100.0 * c.dash_cells_at_full_power;
  const Cell self = game.player_cell(keeper);
  for (std::size_t t = 0; t < ball_path.size(); ++t) {
    const double run = std::max(0.0, static_cast<double>(t) + 1 - params.keeper_reaction) * speed;
    if (distance(self, ball_path[t]) <= run + params.catch_reach)
      return go_to(game, keeper, ball_path[t], params.keeper_power);
  }
  const Cell goal = c.goal_cell(game.team(keeper));  // a team's own goal is at the end it starts in
  const Cell ball = game.ball();
  const double out = std::min(params.keeper_max_out, params.keeper_out * distance(goal, ball));
  const double d = std::max(distance(goal, ball), 1.0);
  Cell spot{round_to_int(goal.x + (ball.x - goal.x) * out / d),
            round_to_int(goal.y + (ball.y - goal.y) * out / d)};
  spot.x = std::clamp(spot.x, 0, c.length - 1);
  spot.y = std::clamp(spot.y, c.goal_top(), c.goal_bottom());
  if (game.kickable(keeper) || distance(self, ball) <= params.catch_reach)
    spot = ball;  // a ball in reach: go for it
  return go_to(game, keeper, spot, params.keeper_power);
}

bool keeper_can_catch(const Game& game, int keeper, const OpponentParams& params,
                      std::optional<Cell> ball_before) {
  const Side own = game.team(keeper);
  const Cell k = game.player_cell(keeper), b = game.ball(), a = ball_before.value_or(b);
  // the nearest point of the ball's way this tick: a fast ball passes a keeper between two cells
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((k.x - a.x) * dx + (k.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  const double near = std::hypot(a.x + t * dx - k.x, a.y + t * dy - k.y);
  return in_penalty_area(game.config(), b, own) && near <= params.catch_reach + 1e-9;
}

Command defender_command(const Game& game, int defender, bool clears, const OpponentParams& params) {
  if (!game.kickable(defender)) return go_to(game, defender, game.ball(), params.defender_power);
  if (!clears) return Command::none();
  // It came at the ball from the goal side, so straight ahead is upfield: kicked at once, as
  // rcssserver lets a player kick any way (which SimpleSoccer's RoboCup emulation does not).
  const Cell far_goal = game.config().goal_cell(opponent(game.team(defender)));
  const double dir = normalize_degrees(direction_to(game.ball(), far_goal) - game.facing(defender));
  return Command::kick(game.config().robocup_emulation ? 0 : dir, 100);
}

}  // namespace simplesoccer
