#include "skills/player.hpp"

#include <cmath>

namespace skills {
namespace {

// Turning first is skipped for targets this close to straight ahead.
constexpr double kAimTolerance = 10.0;
constexpr double kHuntPower = 100.0;

}  // namespace

Player::Player(const brain::Engine& engine, DefaultAction default_action, std::uint64_t seed)
    : engine_(&engine), default_(default_action), seed_(seed) {}

void Player::reset(std::uint64_t seed) {
  seed_ = seed;
  rng_.reset();
  size_ = next_ = 0;
  going_to_ball_ = false;
  hunting_ = 0;
  draws_ = 0;
  last_ = {};
}

void Player::use_memo(brain::DecisionMemo* memo) {
  memo_ = memo;
  if (memo_) memo_->use(*engine_);
}

std::mt19937_64& Player::rng() {
  if (!rng_) rng_.emplace(seed_);
  return *rng_;
}

double Player::random_direction() {
  ++draws_;
  const double u = static_cast<double>(rng()() >> 11) * 0x1.0p-53;  // portable uniform [0, 1)
  return 360.0 * u - 180.0;
}

void Player::aim(Primitive::Kind kind, double direction, double power, const Body& body) {
  if (body.directional()) {
    push({kind, direction, power});
    return;
  }
  if (std::abs(direction) > kAimTolerance) push({Primitive::Kind::Turn, direction, 0});
  push({kind, 0, power});
}

void Player::issue(const Primitive& p, Body& body) const {
  switch (p.kind) {
    case Primitive::Kind::Turn: body.turn(p.direction); break;
    case Primitive::Kind::Dash: body.dash(p.direction, p.power); break;
    case Primitive::Kind::Kick: body.kick(p.direction, p.power); break;
  }
}

void Player::act(const Senses& s, Body& body) {
  const brain::Percept& p = s.percept;
  if (going_to_ball_) {
    if (p.ball_visible && !s.ball_kickable) {
      size_ = next_ = 0;
      aim(Primitive::Kind::Dash, p.ball_direction, go_power_, body);
      issue(queue_[static_cast<std::size_t>(next_++)], body);
      last_.source = Act::Source::GoToBall;
      return;
    }
    going_to_ball_ = false;
  }
  if (next_ < size_) {
    issue(queue_[static_cast<std::size_t>(next_++)], body);
    last_.source = Act::Source::Queued;
    return;
  }
  if (hunting_ > 0 && !p.ball_visible) {
    --hunting_;
    issue(hunt_run_, body);
    last_.source = Act::Source::Default;
    return;
  }
  hunting_ = 0;
  size_ = next_ = 0;
  last_.decision = memo_ ? memo_->decide(p) : engine_->decide(p);
  if (last_.decision.fired) {
    last_.source = Act::Source::Rule;
    perform(last_.decision.output, s, body);
    // A chosen skill that cannot act leaves the player as undecided as no rule at all.
    if (size_ == 0 && !going_to_ball_ && last_.decision.output.action != brain::Action::DoNothing) {
      last_.source = Act::Source::Default;
      hunt(default_, s, body);
    }
  } else {
    last_.source = default_ == DefaultAction::None ? Act::Source::Idle : Act::Source::Default;
    hunt(default_, s, body);
  }
  if (next_ < size_) issue(queue_[static_cast<std::size_t>(next_++)], body);
}

void Player::perform(const brain::ActionOutput& out, const Senses& s, Body& body) {
  using brain::Action;
  using Kind = Primitive::Kind;
  const brain::Percept& p = s.percept;
  const double power = out.power;
  switch (out.action) {
    case Action::Turn: push({Kind::Turn, out.direction, 0}); break;
    case Action::Dash:
      if (out.has_direction)
        aim(Kind::Dash, out.direction, power, body);
      else
        push({Kind::Dash, 0, power});
      break;
    case Action::Kick:
      if (!s.ball_kickable) break;
      if (out.has_direction)
        aim(Kind::Kick, out.direction, power, body);
      else
        push({Kind::Kick, 0, power});
      break;
    case Action::RunTowardGoal:
      if (p.goal_visible) aim(Kind::Dash, p.goal_direction, power, body);
      break;
    case Action::RunTowardBall:
      if (p.ball_visible) aim(Kind::Dash, p.ball_direction, power, body);
      break;
    case Action::GoToBall:
      if (p.ball_visible && !s.ball_kickable) {
        going_to_ball_ = true;
        go_power_ = power;
        aim(Kind::Dash, p.ball_direction, power, body);
      }
      break;
    case Action::KickTowardGoal:
      if (p.goal_visible && s.ball_kickable) aim(Kind::Kick, p.goal_direction, power, body);
      break;
    case Action::DribbleTowardGoal:
      if (p.goal_visible && s.ball_kickable) {
        aim(Kind::Kick, p.goal_direction, power, body);
        push({Kind::Dash, body.directional() ? p.goal_direction : 0.0, power});
      }
      break;
    case Action::Dribble:
      if (s.ball_kickable) {
        push({Kind::Kick, 0, power});
        push({Kind::Dash, 0, power});
      }
      break;
    case Action::DoNothing: break;
    case Action::Hunt: hunt(DefaultAction::Hunt2, s, body); break;
    case Action::Shoot:
      if (s.shot_direction && s.ball_kickable) aim(Kind::Kick, *s.shot_direction, power, body);
      break;
  }
}

void Player::run_random(const Body& body) {
  aim(Primitive::Kind::Dash, random_direction(), kHuntPower, body);
  hunt_run_ = queue_[static_cast<std::size_t>(size_ - 1)];  // after any turn: straight on
  hunting_ = kHuntTicks - 1;
}

void Player::hunt(DefaultAction which, const Senses& s, Body& body) {
  const brain::Percept& p = s.percept;
  switch (which) {
    case DefaultAction::None: break;
    case DefaultAction::Hunt1:  // Goto Ball
      if (!p.ball_visible)
        run_random(body);
      else if (!s.ball_kickable)
        aim(Primitive::Kind::Dash, p.ball_direction, kHuntPower, body);
      break;
    case DefaultAction::Hunt2:  // Locate Ball
      if (!p.ball_visible) run_random(body);
      break;
    case DefaultAction::Hunt3:  // Random Turn
      ++draws_;
      push({Primitive::Kind::Turn, (rng()() >> 63) ? 90.0 : -90.0, 0});
      break;
  }
}

}  // namespace skills
