#include "rcss/world.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>
#include <span>

#include "rcss/say.hpp"
#include "skills/shot.hpp"

namespace rcss {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

WorldModel::WorldModel(WorldConfig config) : config_(config) { looked_.fill(-1); }

namespace {
constexpr double kSector = 10;  // degrees of one looked_ sector
std::size_t sector(double dir) {
  return static_cast<std::size_t>(std::floor((normalize_deg(dir) + 180) / kSector)) % kLookSectors;
}
}  // namespace

double WorldModel::view_angle(std::string_view width) const {
  const double rate = width == "narrow" ? 2.0 / 3 : width == "wide" ? 2.0 : 4.0 / 3;
  return rate * visible_angle_;
}

int WorldModel::looked_at(double dir) const { return looked_[sector(dir)]; }

void WorldModel::apply(const Message& m) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Init:
    case K::Reconnect:
      if (m.side == Side::None) break;  // trainer
      side_ = m.side;
      if (m.kind == K::Init) unum_ = m.unum;
      set_mode(m.mode);
      pose_.body = side_ == Side::Right ? 180 : 0;
      break;
    case K::ServerParam:
    case K::PlayerType: on_params(m); break;
    case K::ChangePlayerType:  // a coach's choice, or the server's own at the first kick-off
      if (m.unum == unum_ && m.player_type >= 0 && m.player_type < static_cast<int>(types_.size())) {
        type_ = m.player_type;
        physics_ = types_[static_cast<std::size_t>(type_)];
      }
      break;
    case K::SenseBody: on_sense_body(m.body); break;
    case K::See: on_see(m); break;
    case K::Hear:
      if (m.hear.sender == Hear::Sender::Referee && m.hear.referee.changes_mode) set_mode(m.hear.referee);
      if (m.hear.sender == Hear::Sender::Ally && m.hear.unum != unum_) hear_mate(m.hear);
      break;
    default: break;
  }
}

void WorldModel::set_mode(const RefereeCall& call) {
  // the referee stops the ball for a set play (and places it): its old roll would send a player
  // that cannot see it after a ball that lies still
  if (call.mode != PlayMode::PlayOn && call.mode != mode_.mode) {
    if (const std::optional<Spot> now = ball_now(); now && step_ > ball_.seen_step) {
      ball_.x = now->x;  // where it stopped
      ball_.y = now->y;
    }
    ball_.vx = 0;
    ball_.vy = 0;
    place_ball(call);
  }
  mode_ = call;
  mode_text_.assign(call.text);
}

// Where rcssserver's referee puts the ball for a goal kick or a corner, on the side of the goal
// where it went out: believed there, a keeper that had last seen the ball go out 25 m aside ran
// there for 30 cycles, and the referee dropped its goal kick.
void WorldModel::place_ball(const RefereeCall& call) {
  constexpr double kGoalAreaLength = 5.5, kGoalAreaHalfWidth = 9.16, kCornerMargin = 1;
  if (!ball_.known || !ball_.global) return;             // never seen: there is no side to go by
  const double east = call.side == Side::Left ? 1 : -1;  // +1: the side kicking attacks toward +x
  const double y = ball_.y > 0 ? 1 : -1;
  if (call.mode == PlayMode::GoalKick) {
    ball_.x = -east * (kPitchHalfLength - kGoalAreaLength);
    ball_.y = y * kGoalAreaHalfWidth;
  } else if (call.mode == PlayMode::CornerKick) {
    ball_.x = east * (kPitchHalfLength - kCornerMargin);
    ball_.y = y * (kPitchHalfWidth - kCornerMargin);
  }
}

namespace {

// A parameter the player's arithmetic relies on: a value that is not finite or lies outside
// what any server configuration gives keeps the fallback, with a warning (a NaN moment of
// inertia would make every turn (turn 0)).
double checked(const Message& m, std::string_view name, double fallback, double lo, double hi) {
  const double v = m.param(name, fallback);
  if (std::isfinite(v) && v >= lo && v <= hi) return v;
  spdlog::warn("server parameter {} = {} is outside [{}, {}]; keeping {}", name, v, lo, hi, fallback);
  return fallback;
}

}  // namespace

double TackleParams::chance(double ahead, double aside, bool foul) const {
  const double reach = ahead < 0 ? back_dist : dist;
  if (reach <= 0) return 0;
  const double e = foul ? foul_exponent : exponent;
  const double fail = std::pow(std::abs(ahead) / reach, e) + std::pow(std::abs(aside) / width, e);
  return std::max(0.0, 1 - fail);
}

PlayerPhysics read_physics(const Message& m, PlayerPhysics p) {
  p.decay = checked(m, "player_decay", p.decay, 0, 0.99);
  p.inertia_moment = checked(m, "inertia_moment", p.inertia_moment, 0, 100);
  p.size = checked(m, "player_size", p.size, 0.01, 10);
  p.kickable_margin = checked(m, "kickable_margin", p.kickable_margin, 0.01, 10);
  p.dash_power_rate = checked(m, "dash_power_rate", p.dash_power_rate, 0, 1);
  p.effort_max = checked(m, "effort_max", p.effort_max, 0, 10);
  p.speed_max = checked(m, "player_speed_max", p.speed_max, 0, 100);
  if (m.kind == Message::Kind::PlayerType)
    p.catch_stretch = checked(m, "catchable_area_l_stretch", p.catch_stretch, 1, 2);
  return p;
}

void WorldModel::on_params(const Message& m) {
  if (m.kind == Message::Kind::ServerParam) {
    ball_size_ = checked(m, "ball_size", ball_size_, 0.01, 10);
    ball_decay_ = checked(m, "ball_decay", ball_decay_, 0, 1);
    tackle_.dist = checked(m, "tackle_dist", tackle_.dist, 0, 10);
    tackle_.back_dist = checked(m, "tackle_back_dist", tackle_.back_dist, 0, 10);
    tackle_.width = checked(m, "tackle_width", tackle_.width, 0.01, 10);
    tackle_.exponent = checked(m, "tackle_exponent", tackle_.exponent, 0.1, 100);
    tackle_.foul_exponent = checked(m, "foul_exponent", tackle_.foul_exponent, 0.1, 100);
    kick_power_rate_ = checked(m, "kick_power_rate", kick_power_rate_, 0, 1);
    ball_accel_max_ = checked(m, "ball_accel_max", ball_accel_max_, 0, 100);
    ball_speed_max_ = checked(m, "ball_speed_max", ball_speed_max_, 0, 100);
    catchable_length_ = checked(m, "catchable_area_l", catchable_length_, 0, 10);
    visible_angle_ = checked(m, "visible_angle", visible_angle_, 1, 360);
    // half_time is sent in seconds; the referee counts it in steps of simulator_step ms
    const double half = m.param("half_time", 300), step = checked(m, "simulator_step", 100, 1, 1000);
    half_time_ =
        std::isfinite(half) && half > 0 && half < 1e6 ? static_cast<int>(half * 1000 / step + 0.5) : -1;
    noise_.land_qstep = checked(m, "quantize_step_l", noise_.land_qstep, 0, 1);
    physics_ = read_physics(m, physics_);
    types_[0] = physics_;
    return;
  }
  if (m.unum < 0 || m.unum >= static_cast<int>(types_.size())) return;
  PlayerPhysics& t = types_[static_cast<std::size_t>(m.unum)];
  t = read_physics(m, t);
  types_sent_ = std::max(types_sent_, m.unum + 1);
  if (m.unum == type_) {
    physics_ = t;
    noise_.land_dist_rate = checked(m, "land_dist_noise_rate", noise_.land_dist_rate, 0, 1);
    noise_.land_focus_rate = checked(m, "land_focus_dist_noise_rate", noise_.land_focus_rate, 0, 1);
  }
}

const PlayerPhysics& WorldModel::fastest_type() const {
  const auto end = types_.begin() + types_sent_;
  return *std::max_element(types_.begin(), end, [](const PlayerPhysics& a, const PlayerPhysics& b) {
    return a.top_speed() < b.top_speed();
  });
}

double WorldModel::widest_kick_reach() const {
  double widest = 0;
  for (auto t = types_.begin(); t != types_.begin() + types_sent_; ++t)
    widest = std::max(widest, t->size + t->kickable_margin);
  return widest + ball_size_;
}

void WorldModel::sent_move(double x, double y) {
  pending_move_ = true;
  const double s = side_ == Side::Right ? -1 : 1;  // the server mirrors a right player's move
  move_x_ = s * x;
  move_y_ = s * y;
}

void WorldModel::on_sense_body(const SenseBody& b) {
  ++step_;
  time_ = b.time;
  if (!b.view_width.empty()) view_width_.assign(b.view_width);
  pose_.neck = b.head_angle;
  if (have_body_) {
    if (b.turn > last_body_.turn && pending_turn_ != 0) {
      const double turned = pending_turn_ / (1 + physics_.inertia_moment * last_body_.speed);
      pose_.body = normalize_deg(pose_.body + turned);
      pose_.sd_head += 0.1 * std::abs(turned);
    }
    if (b.move > last_body_.move && pending_move_) {
      pose_.x = move_x_;
      pose_.y = move_y_;
      pose_.sd_position = 0.1;
      pose_.valid = true;
    }
    // pos(t+1) = pos(t) + v, and the server reports v after this step's decay
    const double dir = (b.has_speed_direction ? b.speed_direction : 0) + pose_.head();
    const double v = b.speed / physics_.decay;
    pose_.x += v * std::cos(dir * kDeg);
    pose_.y += v * std::sin(dir * kDeg);
    pose_.sd_position += 0.02 + 0.05 * v;
    pose_.sd_head += 0.2;
  }
  move_ignored_ = have_body_ && pending_move_ && b.move <= last_body_.move;
  pending_turn_ = 0;
  pending_move_ = false;
  last_body_ = b;
  have_body_ = true;
}

void WorldModel::on_see(const Message& m) {
  time_ = m.time;
  const Prior prior{{pose_.x, pose_.y, pose_.head()}, pose_.sd_position, pose_.sd_head};
  fix_ = localise(m.objects, noise_, pose_.valid ? &prior : nullptr);
  if (fix_.ok) {
    pose_.x = fix_.pose.x;
    pose_.y = fix_.pose.y;
    pose_.body = normalize_deg(fix_.pose.head - pose_.neck);
    pose_.sd_position = fix_.sd_position;
    pose_.sd_head = fix_.sd_head;
    pose_.valid = true;
    pose_.last_fix = step_;
  }
  if (pose_.valid) {  // the sectors whose middle the cone covers
    const double half = view_angle(view_width_) / 2;
    for (std::size_t i = 0; i < looked_.size(); ++i) {
      const double middle = -180 + kSector * (static_cast<double>(i) + 0.5);
      if (std::abs(normalize_deg(middle - pose_.head())) <= half) looked_[i] = step_;
    }
  }
  for (const SeenObject& o : m.objects) {
    if ((o.type == SeenObject::Type::Ball || o.type == SeenObject::Type::CloseBall) && o.has_distance)
      see_ball(o);
    if (o.type == SeenObject::Type::Player && o.has_distance && o.unum > 0 && o.unum <= 11 &&
        !team_.empty() && !o.team.empty())
      see_player(o, (o.team == team_ ? mates_ : opponents_)[static_cast<std::size_t>(o.unum)]);
  }
  // beyond unum_far_length (20 m) the server names the team but not the number: such a player
  // is taken for the one of that team, not seen this step, that could have got there since it
  // was last seen (about a metre a cycle), the nearest such; an opponent that is nobody is kept
  // without a number
  std::vector<Mate> fresh;
  for (const SeenObject& o : m.objects) {
    if (o.type != SeenObject::Type::Player || !o.has_distance || o.unum != 0 || team_.empty() ||
        o.team.empty())
      continue;
    const bool mate = o.team == team_;
    if (!see_unnamed(o, mate ? mates_ : opponents_) && !mate && pose_.valid && fresh.size() < 11) {
      Mate seen;
      see_player(o, seen);
      fresh.push_back(seen);
    }
  }
  keep_unnamed(fresh);
  close_.clear();
  close_step_ = step_;
  for (const SeenObject& o : m.objects)
    if (o.type == SeenObject::Type::ClosePlayer && o.has_distance && pose_.valid && close_.size() < 22) {
      Mate seen;
      see_player(o, seen);
      close_.push_back(seen.at);
    }
  see_touch(m);
}

// The side of the other player seen nearest the ball, if within kicking reach of it: the last
// to have been able to play it.
void WorldModel::see_touch(const Message& m) {
  if (ball_.seen_step != step_ || !pose_.valid) return;
  constexpr double kReach = 1.2;  // metres: about any player type's kickable distance
  const double a = (pose_.head() + ball_.direction) * kDeg;
  const double bx = ball_.distance * std::cos(a), by = ball_.distance * std::sin(a);  // relative
  double nearest = kReach;
  for (const SeenObject& o : m.objects) {
    if (o.type != SeenObject::Type::Player || !o.has_distance || o.team.empty()) continue;
    const double p = (pose_.head() + o.direction) * kDeg;
    const double d = std::hypot(o.distance * std::cos(p) - bx, o.distance * std::sin(p) - by);
    if (d < nearest) {
      nearest = d;
      last_touch_ = o.team == team_ ? Touch::Mate : Touch::Opponent;
    }
  }
}

void WorldModel::see_player(const SeenObject& o, Mate& m) const {
  if (!pose_.valid) return;
  const double a = (pose_.head() + o.direction) * kDeg;
  m.seen_step = step_;
  m.at = {pose_.x + o.distance * std::cos(a), pose_.y + o.distance * std::sin(a)};
  if (o.tackling) m.tackling_step = step_;
  if (o.has_body) {  // the see gives it relative to this player's head
    m.body = normalize_deg(pose_.head() + o.body_direction);
    m.body_step = step_;
  }
}

// The cone just seen shows whether an unnamed opponent kept from before is still where it was
// (the server shows players to team_far_length, 40 m); what it does not cover is kept.
void WorldModel::keep_unnamed(const std::vector<Mate>& fresh) {
  const double half = view_angle(view_width_) / 2;
  std::erase_if(unnamed_, [&](const Mate& m) {
    const double dx = m.at.x - pose_.x, dy = m.at.y - pose_.y;
    const bool in_cone = pose_.valid && std::hypot(dx, dy) < 40 &&
                         std::abs(normalize_deg(std::atan2(dy, dx) / kDeg - pose_.head())) < half - 5;
    return in_cone || step_ - m.seen_step > kUnnamedMemory;
  });
  for (const Mate& m : fresh)
    if (unnamed_.size() < 11) unnamed_.push_back(m);
}

bool WorldModel::see_unnamed(const SeenObject& o, std::array<Mate, 12>& team) const {
  if (!pose_.valid) return false;
  Mate seen;
  see_player(o, seen);
  Mate* best = nullptr;
  double nearest = 1e9;
  for (std::size_t u = 1; u < team.size(); ++u) {
    Mate& m = team[u];
    if (m.seen_step < 0 || m.seen_step == step_) continue;  // never seen (this player itself), or seen now
    const double d = std::hypot(m.at.x - seen.at.x, m.at.y - seen.at.y);
    const double reach = 2 + 1.1 * (step_ - m.seen_step);  // metres: the see's noise and a fast run
    if (d < reach && d < nearest) {
      nearest = d;
      best = &m;
    }
  }
  if (best) *best = seen;
  return best != nullptr;
}

double WorldModel::kick_rate() const {
  double distance = 0, direction = 0;
  ball_relative(distance, direction);
  return kick_rate(distance, direction);
}

double WorldModel::kick_rate(double distance, double direction) const {
  const double gap = std::max(distance - physics_.size - ball_size_, 0.0);
  const double weakening = 0.25 * std::abs(direction) / 180 + 0.25 * gap / physics_.kickable_margin;
  return kick_power_rate_ * std::max(1 - weakening, 0.1);
}

void WorldModel::sent_kick(double power, double direction) {
  const std::optional<Spot> at = ball_now();
  if (!at || !pose_.valid || step_ - ball_.seen_step > config_.ball_memory) return;
  double distance = 0, relative = 0;
  ball_relative(distance, relative);
  if (distance > kickable_area()) return;  // the server ignores it
  const double accel = std::min(power * kick_rate(), ball_accel_max_);
  const double a = (pose_.body + direction) * kDeg;
  const double decay = std::pow(ball_decay_, step_ - ball_.seen_step);
  double vx = ball_.vx * decay + accel * std::cos(a), vy = ball_.vy * decay + accel * std::sin(a);
  if (const double speed = std::hypot(vx, vy); speed > ball_speed_max_) {
    vx *= ball_speed_max_ / speed;
    vy *= ball_speed_max_ / speed;
  }
  // believed as if seen now, where it is, with the velocity it leaves with
  ball_.x = at->x;
  ball_.y = at->y;
  ball_.vx = vx;
  ball_.vy = vy;
  ball_.distance = distance;
  ball_.direction = normalize_deg(relative - pose_.neck);
  ball_.seen_step = step_;
  kicked_step_ = step_;
}

std::optional<Spot> WorldModel::ball_now() const {
  if (!ball_.known || !ball_.global) return std::nullopt;
  const int age = step_ - ball_.seen_step;
  const double roll = age <= 0 ? 0 : (1 - std::pow(ball_decay_, age)) / (1 - ball_decay_);
  return Spot{ball_.x + ball_.vx * roll, ball_.y + ball_.vy * roll};
}

void WorldModel::see_ball(const SeenObject& o) {
  BallMemory b;
  b.known = true;
  b.seen_step = step_;
  b.distance = o.distance;
  b.direction = o.direction;
  if (pose_.valid) {
    const double a = (pose_.head() + o.direction) * kDeg;
    b.global = true;
    b.x = pose_.x + o.distance * std::cos(a);
    b.y = pose_.y + o.distance * std::sin(a);
    const int dt = step_ - ball_.seen_step;
    if (o.has_change) {
      // the server's distance and direction changes: the ball's velocity relative to ours
      const double tangential = o.dir_change * kDeg * o.distance;
      const double mine = (last_body_.has_speed_direction ? last_body_.speed_direction : 0) + pose_.head();
      b.vx =
          o.dist_change * std::cos(a) - tangential * std::sin(a) + last_body_.speed * std::cos(mine * kDeg);
      b.vy =
          o.dist_change * std::sin(a) + tangential * std::cos(a) + last_body_.speed * std::sin(mine * kDeg);
    } else if (ball_.known && ball_.global && dt > 0 && dt <= 3) {
      // the ball moved by its velocity before each cycle's decay: v / decay + v / decay^2 ...
      double cycles = 0;
      for (int k = 1; k <= dt; ++k) cycles += std::pow(ball_decay_, -k);
      b.vx = (b.x - ball_.x) / cycles;
      b.vy = (b.y - ball_.y) / cycles;
    }
  }
  // a see after this step's kick shows the ball before the kick acts on it
  if (kicked_step_ == step_) {
    b.vx = ball_.vx;
    b.vy = ball_.vy;
  }
  ball_ = b;
}

// A teammate's say, heard the cycle after it was said (librcsc's format): its ball stands in
// for ours when we have not seen the ball since.
void WorldModel::hear_mate(const Hear& h) {
  const say::Heard heard = say::decode(h.text, ball_speed_max_);
  const double f = team_frame();
  if (heard.pass)
    pass_ = {step_ - 1, h.unum, heard.pass->receiver, f * heard.pass->receive_point.x,
             f * heard.pass->receive_point.y};
  if (heard.offside_line) offside_line_ = {step_ - 1, *heard.offside_line};
  if (!heard.ball || (ball_.known && ball_.seen_step >= step_ - 1)) return;
  BallMemory b;
  b.known = b.global = true;
  b.seen_step = step_ - 1;
  b.heard_from = h.unum;
  b.x = f * heard.ball->pos.x;
  b.y = f * heard.ball->pos.y;
  b.vx = f * heard.ball->vel.x;
  b.vy = f * heard.ball->vel.y;
  ball_ = b;
}

// Distance and body-relative direction of the ball now: as seen this step, else predicted
// from its last global position (rolling with the server's decay) and the current pose.
void WorldModel::ball_relative(double& distance, double& direction) const {
  const int age = step_ - ball_.seen_step;
  if (age == 0 || !ball_.global || !pose_.valid) {
    distance = ball_.distance;
    direction = normalize_deg(ball_.direction + pose_.neck);
    return;
  }
  const double roll = (1 - std::pow(ball_decay_, age)) / (1 - ball_decay_);
  const double bx = ball_.x + ball_.vx * roll, by = ball_.y + ball_.vy * roll;
  distance = std::hypot(bx - pose_.x, by - pose_.y);
  direction = normalize_deg(std::atan2(by - pose_.y, bx - pose_.x) / kDeg - pose_.body);
}

skills::Senses WorldModel::senses() const {
  skills::Senses s;
  brain::Percept& p = s.percept;
  if (ball_.known && step_ - ball_.seen_step <= config_.ball_memory) {
    p.ball_visible = true;
    ball_relative(p.ball_distance, p.ball_direction);
    s.ball_kickable = p.ball_distance <= kickable_area();
  }
  if (pose_.valid && pose_.sd_position <= config_.max_goal_sd) {
    const double dx = goal_x() - pose_.x, dy = -pose_.y;
    p.goal_visible = true;
    p.goal_distance = std::hypot(dx, dy);
    p.goal_direction = normalize_deg(std::atan2(dy, dx) / kDeg - pose_.body);
    if (s.ball_kickable) s.shot_direction = shot_direction();
    nearest_opponent(p);
  }
  return s;
}

// The Opponent premises' object: the nearest opponent seen in the last config_.opponent_memory
// cycles, where it was then, from where this player is now.
void WorldModel::nearest_opponent(brain::Percept& p) const {
  for (int u = 1; u <= 11; ++u) {
    const Mate& o = opponents_[static_cast<std::size_t>(u)];
    if (o.seen_step < 0 || step_ - o.seen_step > config_.opponent_memory) continue;
    const double d = std::hypot(o.at.x - pose_.x, o.at.y - pose_.y);
    if (p.opponent_visible && d >= p.opponent_distance) continue;
    p.opponent_visible = true;
    p.opponent_distance = d;
    p.opponent_direction = normalize_deg(std::atan2(o.at.y - pose_.y, o.at.x - pose_.x) / kDeg - pose_.body);
  }
}

// The Shoot skill's aim (skills/shot.hpp) past the opponents seen in the last kShotMemory cycles:
// a full kick of the ball where it lies, opponents of the fastest type that start a cycle late
// (they must see the kick) and take the ball within a goalkeeper's catch.
double WorldModel::shot_direction() const {
  constexpr int kShotMemory = 10;
  std::array<skills::Point, 11> in_way;
  std::size_t n = 0;
  for (int u = 1; u <= 11; ++u) {
    const Mate& o = opponents_[static_cast<std::size_t>(u)];
    if (o.seen_step >= 0 && step_ - o.seen_step <= kShotMemory) in_way[n++] = {o.at.x, o.at.y};
  }
  const Spot ball = ball_now().value_or(Spot{pose_.x, pose_.y});
  const double speed = std::min(ball_speed_max_, kick_rate() * 100), run = fastest_type().top_speed();
  const skills::Aim aim = skills::best_aim({ball.x, ball.y}, goal_x(), skills::kAimWidth * kGoalHalfWidth, 9,
                                           std::span<const skills::Point>(in_way.data(), n),
                                           {speed, ball_decay_, catchable_length_},
                                           [run](int cycles) { return run * std::max(cycles - 1, 0); });
  return normalize_deg(std::atan2(aim.at.y - ball.y, aim.at.x - ball.x) / kDeg - pose_.body);
}

}  // namespace rcss
