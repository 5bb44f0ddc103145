#include "rcss/session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "brain/text_io.hpp"
#include "rcss/commands.hpp"

namespace rcss {

void Commands::turn(double d) {
  // The server turns by moment / (1 + inertia * speed): ask for what makes `d` happen.
  moment_ = std::clamp(d * (1 + inertia_ * speed_), -180.0, 180.0);
  set(turn_command(moment_));
}

void Commands::dash(double d, double p) {
  p = std::clamp(p, -dash_limit_, dash_limit_);
  set(directional_ && d != 0 ? dash_command(p, d) : dash_command(p));
}

void Commands::kick(double d, double p) { kick_at(directional_ ? d : 0.0, p); }

void Commands::kick_at(double d, double p) {
  if (command_) return;
  p = std::clamp(p, 0.0, 100.0);
  kick_ = {p, d};
  set(kick_command(p, d));
}

void Commands::dash_at(double d, double p) {
  p = std::clamp(p, -dash_limit_, dash_limit_);
  set(d != 0 ? dash_command(p, d) : dash_command(p));
}

void Commands::catch_ball(double d) { set(catch_command(d)); }

void Commands::tackle(double d, bool foul) { set(tackle_command(d, foul)); }

void Commands::turn_neck(double m) {
  if (!neck_) neck_ = turn_neck_command(std::clamp(m, -180.0, 180.0));
}

void Commands::change_view(std::string_view width) {
  if (!view_) view_ = change_view_command(width);
}

void Commands::say(std::string_view message) {
  if (!say_) say_ = say_command(message);
}

void Commands::attend(int unum) {
  if (!attention_) attention_ = attentionto_command(unum);
}

Session::Session(const brain::Engine& engine, SessionConfig config, Tactics* tactics)
    : config_(std::move(config)),
      tactics_(tactics),
      player_(engine, config_.default_action, config_.seed),
      world_(config_.world) {
  world_.set_team(config_.team);
}

void Session::play(const brain::Engine& engine, std::uint64_t seed) {
  player_ = skills::Player(engine, config_.default_action, seed);
}

std::string Session::hello() const {
  if (config_.reconnect_unum > 0) return reconnect_command(config_.team, config_.reconnect_unum);
  return init_command(config_.team, config_.version, config_.goalie);
}

void Session::note_once(std::string_view what, std::string_view detail) {
  std::string key(what);
  key += ':';
  key += detail.substr(0, 40);
  if (noted_.size() < 256 && noted_.insert(key).second)
    spdlog::warn("rcssserver {}: {}", what, brain::printable(detail, 200));
}

void Session::handle(std::string_view datagram, std::vector<std::string>& out) {
  out.clear();
  const Message& m = decoder_.decode(datagram);
  on_message(m, out);
}

void Session::on_message(const Message& m, std::vector<std::string>& out) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Malformed:
      ++stats_.ignored;
      note_once("malformed message skipped", m.reason);
      return;
    case K::Unknown:
      ++stats_.ignored;
      note_once("unknown message skipped", m.head);
      return;
    case K::Error:
      ++stats_.errors;
      if (!connected_) refused_ = std::string(m.text);
      note_once("error", m.text);
      return;
    case K::Warning: note_once("warning", m.text); return;
    case K::Init:
    case K::Reconnect:
      if (m.side == Side::None) return;
      connected_ = true;
      world_.apply(m);
      spdlog::info("joined as {} {} on side {} in {}", config_.team, m.unum, m.side == Side::Left ? 'l' : 'r',
                   m.mode.text);
      if (config_.gaussian_see && config_.version >= 19) out.push_back(gaussian_see_command());
      return;
    case K::ServerParam:
      for (const Param& p : m.params)
        if (p.name == "synch_mode" && p.numeric) synch_ = p.value != 0 ? 1 : 0;
      break;
    case K::Ok:
      if (m.text == "gaussian_see") world_.set_noise(SeeNoise::Gaussian);
      return;
    case K::Think:
      synch_ = 1;
      think_since_body_ = true;
      decide(out);
      out.push_back(done_command());
      return;
    case K::Hear:
      if (m.hear.sender == Hear::Sender::Referee) {
        spdlog::debug("cycle {}: referee {}", m.hear.time, brain::printable(m.hear.referee.text, 60));
        if (m.hear.referee.mode == PlayMode::TimeOver) {
          finished_ = true;
          out.push_back(goodbye());
        }
      }
      break;
    default: break;
  }
  world_.apply(m);
  if (m.kind == K::SenseBody) on_sense_body(out);
}

void Session::on_sense_body(std::vector<std::string>& out) {
  ++stats_.cycles;
  decided_this_step_ = false;
  // Without a named synch_mode (v7), a second sense_body with no think between means real time.
  if (synch_ == -1 && stats_.cycles > 1 && !think_since_body_) synch_ = 0;
  think_since_body_ = false;
  if (synch_ == 0) decide(out);
}

void Session::decide(std::vector<std::string>& out) {
  if (decided_this_step_ || !connected_ || finished_) return;
  decided_this_step_ = true;
  const RefereeCall mode = world_.play_mode();
  if (mode.text != mode_text_) {
    mode_text_ = std::string(mode.text);
    moved_in_mode_ = false;
    move_retries_ = 0;
  }
  if (mode.mode == PlayMode::TimeOver) return;
  Commands c(config_.directional, world_.physics().inertia_moment, world_.speed());
  if (mode.mode == PlayMode::BeforeKickOff || mode.mode == PlayMode::Goal) {
    // The referee allows moves only now. One that a tackle's freeze (tackle_cycles, 10 by
    // default) or a foul's swallowed is sent again, a bounded number of times.
    constexpr int kMoveRetries = 15;
    const bool retry = moved_in_mode_ && world_.move_ignored() && move_retries_ < kMoveRetries;
    if (retry) ++move_retries_;
    if (!moved_in_mode_ || retry) {
      const Spot at = tactics_ ? tactics_->kick_off_spot(world_) : Spot{config_.start_x, config_.start_y};
      out.push_back(move_command(at.x, at.y));
      world_.sent_move(at.x, at.y);
      moved_in_mode_ = true;
      ++stats_.body_commands;
    } else if (tactics_ && tactics_->take(world_, c)) {
      send(c, out);  // e.g. face the ball
    }
    return;
  }
  const skills::Senses senses = world_.senses();
  if (!tactics_ || !tactics_->take(world_, c)) {
    player_.act(senses, c);
    ++stats_.decisions;
    if (c.kick()) ++stats_.rule_kicks;
    if (tactics_ && !c.command()) tactics_->idle(world_, c);
  }
  if (tactics_) tactics_->look(world_, c);
  send(c, out);
  if (spdlog::should_log(spdlog::level::debug)) {
    const brain::Percept& p = senses.percept;
    const Estimate& e = world_.pose();
    spdlog::debug(
        "cycle {}: pose ({:.2f},{:.2f},{:.1f}) ball {} {:.1f}/{:.0f} goal {} {:.1f}/{:.0f} {} -> {}",
        world_.time(), e.x, e.y, e.body, p.ball_visible ? "seen" : "unseen", p.ball_distance,
        p.ball_direction, p.goal_visible ? "known" : "unknown", p.goal_distance, p.goal_direction,
        player_.last().decision.fired ? brain::word(player_.last().decision.output.action) : "default",
        c.command().value_or("nothing"));
  }
}

void Session::send(Commands& c, std::vector<std::string>& out) {
  if (c.command()) {
    out.push_back(*c.command());
    if (c.command()->starts_with("(turn ")) world_.sent_turn(c.moment());
    if (c.kick()) world_.sent_kick(c.kick()->first, c.kick()->second);
    ++stats_.body_commands;
  }
  if (c.neck()) {
    out.push_back(*c.neck());
    ++stats_.neck_commands;
  }
  if (c.view()) out.push_back(*c.view());
  if (c.attention()) out.push_back(*c.attention());
  if (c.said()) {
    out.push_back(*c.said());
    ++stats_.says;
  }
}

}  // namespace rcss
