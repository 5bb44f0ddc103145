#include "simplesoccer/opponents.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace simplesoccer {
namespace {

// Each key and its member: whole keys are ints.
struct KeyMember {
  ControllerKey key;
  double OpponentParams::*real = nullptr;
  int OpponentParams::*count = nullptr;
};
constexpr double kMany = 1000;
const std::array<KeyMember, 12> kControllerKeys{{
    {{"keeper_power", 0, 100, false}, &OpponentParams::keeper_power},
    {{"keeper_reaction", 0, kMany, true}, nullptr, &OpponentParams::keeper_reaction},
    {{"keeper_out", 0, 1, false}, &OpponentParams::keeper_out},
    {{"keeper_max_out", 0, kMany, false}, &OpponentParams::keeper_max_out},
    {{"catch_reach", 0, kMany, false}, &OpponentParams::catch_reach},
    {{"catch_probability", 0, 1, false}, &OpponentParams::catch_probability},
    {{"defender_power", 0, 100, false}, &OpponentParams::defender_power},
    {{"clear_probability", 0, 1, false}, &OpponentParams::clear_probability},
    {{"keeper_chase", 0, kMany, true}, nullptr, &OpponentParams::keeper_chase},
    {{"defender_reach", 0, kMany, true}, nullptr, &OpponentParams::defender_reach},
    {{"defender_gap", 0, kMany, false}, &OpponentParams::defender_gap},
    {{"defender_depth", 0, kMany, false}, &OpponentParams::defender_depth},
}};

const KeyMember& member(std::string_view name) {
  for (const KeyMember& k : kControllerKeys)
    if (name == k.key.name) return k;
  throw std::invalid_argument("no SimpleSoccer controller key '" + std::string(name) + "'");
}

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

// The point of the ball's way this tick, from `a` to `b`, nearest to cell `k`: a fast ball
// passes a player between two cells.
std::pair<double, double> nearest_on_way(Cell a, Cell b, Cell k) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((k.x - a.x) * dx + (k.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return {a.x + t * dx, a.y + t * dy};
}

// The cell `along` cells from `from` on the way to `to` (rounded).
Cell toward(Cell from, Cell to, double along) {
  const double d = std::max(distance(from, to), 1.0);
  return {round_to_int(from.x + (to.x - from.x) * along / d),
          round_to_int(from.y + (to.y - from.y) * along / d)};
}

// Ticks for player `p` to get the ball within kicking distance, running at `power`; a player
// that cannot run never gets there.
double ticks_to_ball(const Game& game, int p, double power = 100) {
  const double speed = power / 100.0 * game.config().dash_cells_at_full_power;
  const double d = distance(game.player_cell(p), game.ball()) - game.config().kickable_distance;
  if (d <= 0) return 0;
  return speed > 0 ? std::ceil(d / speed) : std::numeric_limits<double>::infinity();
}

// The fastest of the other team's players to the ball (at full power: their dash is not known).
double their_ticks_to_ball(const Game& game, int p) {
  double best = std::numeric_limits<double>::infinity();
  for (int q = 0; q < game.player_count(); ++q)
    if (game.team(q) != game.team(p)) best = std::min(best, ticks_to_ball(game, q));
  return best;
}

}  // namespace

std::span<const ControllerKey> controller_keys() {
  static const std::array<ControllerKey, kControllerKeys.size()> keys = [] {
    std::array<ControllerKey, kControllerKeys.size()> k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = kControllerKeys[i].key;
    return k;
  }();
  return keys;
}

double controller(const OpponentParams& p, std::string_view name) {
  const KeyMember& k = member(name);
  return k.real ? p.*k.real : p.*k.count;
}

void set_controller(OpponentParams& p, std::string_view name, double value) {
  const KeyMember& k = member(name);
  if (k.real)
    p.*k.real = value;
  else
    p.*k.count = static_cast<int>(std::lround(value));
}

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
  Cell spot = toward(goal, ball, std::min(params.keeper_max_out, params.keeper_out * distance(goal, ball)));
  spot.x = std::clamp(spot.x, 0, c.length - 1);
  spot.y = std::clamp(spot.y, c.goal_top(), c.goal_bottom());
  const bool first = params.keeper_chase > 0 && in_penalty_area(c, ball, game.team(keeper)) &&
                     ticks_to_ball(game, keeper, params.keeper_power) <
                         their_ticks_to_ball(game, keeper) + params.keeper_chase;
  if (first || game.kickable(keeper) || distance(self, ball) <= params.catch_reach)
    spot = ball;  // a ball in reach, or one in its area it gets to in time: go for it
  return go_to(game, keeper, spot, params.keeper_power);
}

bool keeper_can_catch(const Game& game, int keeper, const OpponentParams& params,
                      std::optional<Cell> ball_before) {
  const Cell k = game.player_cell(keeper), b = game.ball();
  const auto [x, y] = nearest_on_way(ball_before.value_or(b), b, k);
  return in_penalty_area(game.config(), b, game.team(keeper)) &&
         std::hypot(x - k.x, y - k.y) <= params.catch_reach + 1e-9;
}

std::optional<Cell> defender_stops(const Game& game, int defender, Cell ball_before) {
  const Cell d = game.player_cell(defender), b = game.ball();
  const double reach = game.config().kickable_distance + 1e-9;
  // a ball it had at its feet (its own clearance) or has there now needs no stopping
  if (b == ball_before || game.kickable(defender) || distance(ball_before, d) <= reach) return std::nullopt;
  const auto [x, y] = nearest_on_way(ball_before, b, d);
  if (std::hypot(x - d.x, y - d.y) > reach) return std::nullopt;
  const Cell at{round_to_int(x), round_to_int(y)};
  return distance(at, d) <= reach ? at : d;  // rounding may leave its reach: then at its feet
}

Command defender_command(const Game& game, int defender, bool clears, const OpponentParams& params) {
  if (!game.kickable(defender)) {
    const Cell ball = game.ball();
    if (params.defender_gap <= 0 || ticks_to_ball(game, defender, params.defender_power) <
                                        their_ticks_to_ball(game, defender) + params.defender_reach)
      return go_to(game, defender, ball, params.defender_power);
    const Cell goal = game.config().goal_cell(game.team(defender));
    const double d = distance(ball, goal);
    const Cell spot =
        toward(goal, ball, std::min(d, std::max(d - params.defender_gap, params.defender_depth)));
    const Config& c = game.config();
    return go_to(game, defender, {std::clamp(spot.x, 0, c.length - 1), std::clamp(spot.y, 0, c.width - 1)},
                 params.defender_power);
  }
  if (!clears) return Command::none();
  // Upfield, toward the other goal. SimpleSoccer's RoboCup emulation kicks only straight ahead,
  // so a defender facing away from upfield turns first (a clearance takes a cycle or two there too).
  const Cell far_goal = game.config().goal_cell(opponent(game.team(defender)));
  const double dir = normalize_degrees(direction_to(game.ball(), far_goal) - game.facing(defender));
  if (!game.config().robocup_emulation) return Command::kick(dir, 100);
  return std::abs(dir) > 45 ? Command::turn(dir) : Command::kick(0, 100);
}

}  // namespace simplesoccer
