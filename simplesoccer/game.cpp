#include "simplesoccer/game.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace simplesoccer {
namespace {

constexpr Cell kNowhere{-1000000, -1000000};

// Cells travelled for a power percentage; bad or out-of-range power is clamped to [0, 100].
// Rounded up, so that any power above zero moves at least one cell: players re-decide every
// tick, so the first cell is what a weak dash or kick mostly achieves.
int power_cells(double power, int cells_at_full_power) {
  const double p = std::isfinite(power) ? std::clamp(power, 0.0, 100.0) : 0.0;
  return static_cast<int>(std::ceil(p / 100.0 * cells_at_full_power - 1e-9));
}

}  // namespace

const char* name(EndReason r) {
  switch (r) {
    case EndReason::None: return "none";
    case EndReason::TickLimit: return "tick_limit";
    case EndReason::Inactivity: return "inactivity";
    case EndReason::GoalTarget: return "goal_target";
    case EndReason::BallOut: return "ball_out";
  }
  return "?";
}

Cell Game::Motion::next() const {
  const double k = done + 1;
  return {origin.x + round_to_int(k * sx), origin.y + round_to_int(k * sy)};
}

// Steps of one cell along the major axis, so every step lands on one of the 8 neighbours.
Game::Motion Game::make_motion(Cell origin, double abs_dir, int cells, Heading& heading) {
  if (!(heading.dir == abs_dir)) {  // NaN at first: never equal
    const double c = std::cos(abs_dir * kDegToRad);
    const double s = std::sin(abs_dir * kDegToRad);
    const double major = std::max(std::abs(c), std::abs(s));
    heading = {abs_dir, c / major, s / major};
  }
  Motion m;
  m.origin = origin;
  m.sx = heading.sx;
  m.sy = heading.sy;
  m.total = cells;
  return m;
}

Game::Game(const Config& config, int west_players, int east_players, std::uint64_t seed) : cfg_(config) {
  validate(cfg_, "simplesoccer config");
  if (west_players < 0 || west_players > kMaxTeamSize || east_players < 0 || east_players > kMaxTeamSize ||
      west_players + east_players == 0)
    throw std::invalid_argument("simplesoccer: team sizes must be 0.." + std::to_string(kMaxTeamSize) +
                                " with at least one player, got " + std::to_string(west_players) + " and " +
                                std::to_string(east_players));
  int free_cells = 0;  // cells of one half outside the centre circle
  for (int x = 0; x < cfg_.centre_x(); ++x)
    for (int y = 0; y < cfg_.width; ++y) free_cells += in_centre_circle({x, y}) ? 0 : 1;
  if (free_cells < std::max(west_players, east_players))
    throw std::invalid_argument("simplesoccer: the field is too small for the teams");
  sizes_ = {west_players, east_players};
  count_ = west_players + east_players;
  diamond_a_ = cfg_.view_length / 2.0;
  diamond_b_ = diamond_a_ * std::tan(cfg_.view_angle / 2.0 * kDegToRad);
  reset(seed);
}

void Game::reset(std::uint64_t seed) {
  rng_.seed(seed);
  stats_ = Stats{};
  stats_.min_ball_goal_distance.fill(std::numeric_limits<double>::infinity());
  events_ = TickEvents{};
  end_ = EndReason::None;
  ball_out_ = false;
  idle_ticks_ = 0;
  for (int p = 0; p < count_; ++p) {
    players_[p] = Player{};
    players_[p].team = p < sizes_[0] ? Side::West : Side::East;
  }
  kick_off_ = sizes_[index(cfg_.kick_off)] > 0 ? cfg_.kick_off : opponent(cfg_.kick_off);
  ball_ = Ball{};
  place_for_kick_off();
  for (int p = 0; p < count_; ++p) {
    players_[p].cell = kNowhere;
    players_[p].facing = players_[p].team == Side::West ? 0.0 : 180.0;
  }
  for (int p = 0; p < count_; ++p)
    players_[p].start = players_[p].cell = random_player_cell(players_[p].team);
  update_views();
}

void Game::place_for_kick_off() {
  const int y =
      cfg_.ball_start == BallStart::CentreSpot ? cfg_.centre_y() : uniform_int(rng_, 0, cfg_.width - 1);
  ball_.cell = {cfg_.centre_x(), y};
  ball_.motion = Motion{};
  ball_.last_kicker = -1;
  ball_touched_ = false;
  note_ball_position();
}

Cell Game::random_player_cell(Side team) {
  const int lo = team == Side::West ? 0 : cfg_.centre_x() + 1;
  const int hi = team == Side::West ? cfg_.centre_x() - 1 : cfg_.length - 1;
  for (;;) {
    const Cell c{uniform_int(rng_, lo, hi), uniform_int(rng_, 0, cfg_.width - 1)};
    if (!occupied(c, -1) && !(team != kick_off_ && in_centre_circle(c))) return c;
  }
}

bool Game::occupied(Cell c, int except) const {
  for (int q = 0; q < count_; ++q)
    if (q != except && players_[q].cell == c) return true;
  return false;
}

bool Game::in_goal(Cell c, Side end) const {
  return c.x == cfg_.goal_cell(end).x && c.y >= cfg_.goal_top() && c.y <= cfg_.goal_bottom();
}

bool Game::in_centre_circle(Cell c) const {
  return distance(c, {cfg_.centre_x(), cfg_.centre_y()}) <= cfg_.centre_circle_radius + 1e-9;
}

bool Game::kickable(int p) const {
  return distance(players_[p].cell, ball_.cell) <= cfg_.kickable_distance + 1e-9;
}

bool Game::at_rest() const {
  for (int p = 0; p < count_; ++p)
    if (players_[p].motion.active()) return false;
  return !ball_.motion.active();
}

void Game::command(int player, const Command& cmd) { players_[player].pending = cmd; }

void Game::tick() {
  if (over()) return;
  events_ = TickEvents{};
  acted_this_tick_ = false;
  apply_commands();
  step_ball();
  for (int p = 0; p < count_; ++p) step_player(p);
  ++stats_.ticks;
  idle_ticks_ = acted_this_tick_ ? 0 : idle_ticks_ + 1;
  check_end();
  update_views();
}

void Game::apply_commands() {
  for (int p = 0; p < count_; ++p) {
    const Command cmd = players_[p].pending;
    players_[p].pending = Command::none();
    if (cmd.type != CommandType::None) apply(p, cmd);
  }
}

void Game::apply(int p, const Command& cmd) {
  Player& pl = players_[p];
  pl.motion = Motion{};  // every new action supersedes the one in progress
  if (cmd.type == CommandType::Turn) {
    const double limit = pl.ran ? cfg_.turn_limit_running : 180.0;  // a runner's inertia
    pl.motion.face = true;
    pl.motion.face_dir =
        normalize_degrees(pl.facing + std::clamp(normalize_degrees(cmd.direction), -limit, limit));
    end_dash(p);
    return;
  }
  const double rel = cfg_.robocup_emulation ? 0.0 : normalize_degrees(cmd.direction);
  const double abs_dir = normalize_degrees(pl.facing + rel);
  if (cmd.type == CommandType::Kick) {
    kick(p, cmd, abs_dir);
    return;
  }
  pl.motion =
      make_motion(pl.cell, abs_dir, power_cells(cmd.power, cfg_.dash_cells_at_full_power), pl.heading);
  pl.motion.face = cmd.face;
  pl.motion.face_dir = abs_dir;
  if (cfg_.dash_speed_by_power) pl.motion.speed = std::clamp(cmd.power / 100.0, 0.0, 1.0);
  if (!pl.motion.active()) end_dash(p);
}

void Game::kick(int p, const Command& cmd, double abs_dir) {
  if (events_.kicker >= 0 || !kickable(p)) return;  // first kick of a tick wins; out of reach does nothing
  if (cfg_.kick_adds_to_roll) {
    add_to_roll(cmd.power, abs_dir);
  } else {
    ball_.motion = make_motion(ball_.cell, abs_dir, power_cells(cmd.power, cfg_.kick_cells_at_full_power),
                               ball_heading_);
    // Whatever the power: a slow ball would be overrun by its kicker, which rcssserver's
    // collisions keep behind it and the grid's do not (README, "SimpleSoccer calibrated").
    ball_.motion.speed = cfg_.kick_speed_at_full_power;
    ball_.stride = 0.0;
  }
  ball_.last_kicker = p;
  ball_touched_ = true;
  events_.kicker = p;
  ++stats_.kicks[index(players_[p].team)];
  ++stats_.players[p].kicks;
  acted_this_tick_ = true;
  players_[p].motion.face = cmd.face;
  players_[p].motion.face_dir = abs_dir;
  end_dash(p);
}

// rcssserver's kick: the kick's velocity, power% of a full kick's, added to the ball's roll and
// capped at a full kick's speed; the ball then rolls as far as that speed decays over.
void Game::add_to_roll(double power, double abs_dir) {
  const Motion& m = ball_.motion;
  double vx = 0, vy = 0;
  if (m.active()) {  // sx, sy step the major axis a cell: the roll's way
    const double len = std::hypot(m.sx, m.sy);
    vx = m.speed * m.sx / len;
    vy = m.speed * m.sy / len;
  }
  const double kick = cfg_.kick_speed_at_full_power * std::clamp(power / 100.0, 0.0, 1.0);
  vx += kick * std::cos(abs_dir * kDegToRad);
  vy += kick * std::sin(abs_dir * kDegToRad);
  const double speed = std::min(std::hypot(vx, vy), cfg_.kick_speed_at_full_power);
  const double full_roll =
      cfg_.kick_cells_at_full_power / cfg_.kick_speed_at_full_power;  // cells a unit of speed
  const bool going_on = m.active();
  ball_.motion =
      make_motion(ball_.cell, std::atan2(vy, vx) / kDegToRad, round_to_int(speed * full_roll), ball_heading_);
  ball_.motion.speed = speed;
  if (!going_on) ball_.stride = 0.0;
}

// Ends the player's action; `face` (and turns) take effect here.
void Game::end_dash(int p) {
  Player& pl = players_[p];
  pl.motion.total = pl.motion.done;
  if (!pl.motion.face || pl.motion.face_dir == pl.facing) return;
  pl.facing = pl.motion.face_dir;
  ++stats_.players[p].turns;
  acted_this_tick_ = true;
}

// The ball rolls `speed` cells per tick (a cell at a time, so goals and walls are met on the
// way), slowing by ball_decay, until it has covered its kick's distance. A ball slower than
// kMinBallSpeed rolls on at that speed, so that every kick is covered in full.
void Game::step_ball() {
  constexpr double kMinBallSpeed = 0.1;
  Motion& m = ball_.motion;
  if (!m.active()) return;
  ball_.stride += std::max(m.speed, kMinBallSpeed);
  m.speed *= cfg_.ball_decay;
  for (; ball_.stride >= 1.0 - 1e-9 && m.active(); ball_.stride -= 1.0)
    if (!roll_one_cell()) return;
}

bool Game::roll_one_cell() {
  Motion& m = ball_.motion;
  const Cell n = m.next();
  if (in_goal(n, Side::West) || in_goal(n, Side::East)) {
    score(in_goal(n, Side::West) ? Side::West : Side::East);
    return false;
  }
  if (!on_field(n)) {  // a wall: the ball stops dead, no rebound
    m.total = m.done;
    ball_out_ = cfg_.ball_out_ends;
    return false;
  }
  ball_.cell = n;
  ++m.done;
  ++stats_.ball_cells_moved;
  note_ball_position();
  return true;
}

void Game::score(Side end) {
  const Side scoring = opponent(end);  // the team attacking this end
  ++stats_.goals[index(scoring)];
  const int k = ball_.last_kicker;
  if (k >= 0) ++(players_[k].team == scoring ? stats_.players[k].goals : stats_.players[k].own_goals);
  events_.goal = true;
  events_.goal_for = scoring;
  events_.scorer = k;
  kick_off_ = sizes_[index(end)] > 0 ? end : scoring;  // the conceding team kicks off
  place_for_kick_off();
  if (cfg_.reset_players_after_goal == AfterGoal::Stay) return;
  for (int p = 0; p < count_; ++p) players_[p].cell = kNowhere;
  for (int p = 0; p < count_; ++p) {
    Player& pl = players_[p];
    pl.cell = cfg_.reset_players_after_goal == AfterGoal::StartCell ? pl.start : random_player_cell(pl.team);
    pl.stride = 0.0;
    pl.facing = pl.team == Side::West ? 0.0 : 180.0;
    pl.motion = Motion{};
  }
}

bool Game::player_may_enter(int p, Cell c) const {
  if (!on_field(c) || occupied(c, p)) return false;
  return ball_touched_ || players_[p].team == kick_off_ || !in_centre_circle(c);
}

void Game::step_player(int p) {
  Player& pl = players_[p];
  pl.ran = false;
  if (!pl.motion.active()) return;
  if (pl.motion.speed < 1.0) {  // a slow dash: a cell once its strides add up to one
    pl.stride += pl.motion.speed;
    if (pl.stride < 1.0 - 1e-9) return;
    pl.stride -= 1.0;
  }
  const Cell n = pl.motion.next();
  if (!player_may_enter(p, n)) {  // blocked: the dash ends here
    end_dash(p);
    return;
  }
  pl.cell = n;
  pl.ran = true;
  ++pl.motion.done;
  ++stats_.players[p].cells_moved;
  acted_this_tick_ = true;
  if (!pl.motion.active()) end_dash(p);
}

void Game::note_ball_position() {
  for (const Side team : {Side::West, Side::East}) {
    double& best = stats_.min_ball_goal_distance[index(team)];
    best = std::min(best, distance(ball_.cell, cfg_.goal_cell(opponent(team))));
  }
}

void Game::check_end() {
  const int most_goals = std::max(stats_.goals[0], stats_.goals[1]);
  if (cfg_.goal_target > 0 && most_goals >= cfg_.goal_target)
    end_ = EndReason::GoalTarget;
  else if (ball_out_)
    end_ = EndReason::BallOut;
  else if (cfg_.inactivity_ticks > 0 && idle_ticks_ >= cfg_.inactivity_ticks)
    end_ = EndReason::Inactivity;
  else if (stats_.ticks >= cfg_.tick_limit)
    end_ = EndReason::TickLimit;
}

void Game::place_player(int p, Cell cell, double facing) {
  players_[p].cell = players_[p].start = cell;
  players_[p].stride = 0.0;
  players_[p].facing = normalize_degrees(facing);
  players_[p].motion = Motion{};
  update_views();
}

void Game::place_ball(Cell cell) {
  ball_.cell = cell;
  ball_.motion = Motion{};
  note_ball_position();
  update_views();
}

void Game::update_views() {
  for (int p = 0; p < count_; ++p) update_view(p);
}

// Inside the rhombus with one vertex at the player, the far vertex view_length ahead and the
// angle view_angle at the player's vertex: |f - a| / a + |l| / b <= 1.
bool Game::in_view(const Player& pl, double cs, double sn, Cell target) const {
  const double dx = target.x - pl.cell.x;
  const double dy = target.y - pl.cell.y;
  const double f = dx * cs + dy * sn;
  const double l = dy * cs - dx * sn;
  return std::abs(f - diamond_a_) * diamond_b_ + std::abs(l) * diamond_a_ <=
         diamond_a_ * diamond_b_ * (1.0 + 1e-9);
}

void Game::see(const Player& pl, double cs, double sn, Cell target, Seen& out) const {
  out.visible = in_view(pl, cs, sn, target) ||
                (cfg_.close_distance > 0 && distance(pl.cell, target) <= cfg_.close_distance);
  if (!out.visible) return;
  out.cell = target;
  out.direction = target == pl.cell ? 0.0 : normalize_degrees(direction_to(pl.cell, target) - pl.facing);
  out.distance = distance(pl.cell, target);
}

void Game::update_view(int p) {
  Player& pl = players_[p];
  View& v = views_[p];
  v.id = p;
  v.team = pl.team;
  v.self = pl.cell;
  v.facing = pl.facing;
  v.attacking = opponent(pl.team);
  if (!(pl.view_facing == pl.facing)) {  // NaN at first: never equal
    pl.view_facing = pl.facing;
    pl.view_cos = std::cos(pl.facing * kDegToRad);
    pl.view_sin = std::sin(pl.facing * kDegToRad);
  }
  const double cs = pl.view_cos, sn = pl.view_sin;
  see(pl, cs, sn, ball_.cell, v.ball);
  for (const Side end : {Side::West, Side::East}) see(pl, cs, sn, cfg_.goal_cell(end), v.goals[index(end)]);
  v.ball_kickable = kickable(p);
  v.seen_player_count = 0;
  Seen s;
  for (int q = 0; q < count_; ++q) {
    if (q == p) continue;
    see(pl, cs, sn, players_[q].cell, s);
    if (s.visible)
      v.seen_players[v.seen_player_count++] = {q, players_[q].team, s.cell, s.direction, s.distance};
  }
}

}  // namespace simplesoccer
