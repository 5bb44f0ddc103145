#include "robocup/pitch.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

#include "brain/membership.hpp"
#include "ga/random.hpp"
#include "rcss/commands.hpp"

namespace robocup {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using Kind = rcss::Message::Kind;

namespace {

constexpr double kGoalX = rcss::kPitchHalfLength;

double to_goal(double x, double y) { return std::hypot(kGoalX - x, y); }

}  // namespace

namespace {

// The value the options give `name` (the last one wins, as on the server's command line).
bool option_on(const std::vector<std::string>& options, const std::string& name, bool fallback) {
  bool on = fallback;
  const std::string prefix = name + "=";
  for (const std::string& o : options)
    if (o.rfind(prefix, 0) == 0) on = o.substr(prefix.size()) == "true" || o.substr(prefix.size()) == "1";
  return on;
}

bool synch_mode(const std::vector<std::string>& options) {
  return option_on(options, "server::synch_mode", false);  // rcssserver's default
}

}  // namespace

void require_referee(const std::vector<std::string>& options, const std::string& source) {
  if (!option_on(options, "server::coach_w_referee", false))
    throw std::invalid_argument(
        source +
        ": needs server::coach_w_referee=true: without it the offline trainer is refused or "
        "the referee is off, and no goal would ever count");
}

void require_synch_mode(const std::vector<std::string>& options, const std::string& source) {
  if (!synch_mode(options))
    throw std::invalid_argument(
        source +
        ": needs server::synch_mode=true: the measurements step thousands of scripted "
        "cycles, which a real-time server would take minutes over");
}

bool stops_play(const rcss::RefereeCall& c) {
  using rcss::PlayMode;
  switch (c.mode) {
    case PlayMode::KickIn:
    case PlayMode::CornerKick:
    case PlayMode::GoalKick:
    case PlayMode::FreeKick:
    case PlayMode::Offside:
    case PlayMode::Foul:
    case PlayMode::GoalieCatch:
    case PlayMode::Penalty: return true;
    case PlayMode::Goal: return c.side != rcss::Side::Left;  // an own goal
    default: return false;
  }
}

Pitch::Pitch(const PitchSettings& settings, const std::atomic<bool>& stop)
    : settings_(settings), stop_(stop), synch_(synch_mode(settings.server.options)) {
  require_referee(settings.server.options, "rcssserver options");
  idle_engine_ = std::make_unique<brain::Engine>(
      brain::RuleSet{}, brain::default_membership(brain::Environment::RoboCup), brain::EngineOptions{});
  std::string last_error;
  for (int attempt = 0; attempt < 3; ++attempt) {
    try {
      start(settings);
      return;
    } catch (const PitchFailure& e) {  // e.g. a port taken between our check and the server's bind
      last_error = e.what();
      spdlog::warn("{}; trying again on other ports", last_error);
    }
  }
  throw PitchFailure(last_error);
}

Pitch::~Pitch() {
  if (player_link_ && session_ && session_->connected()) {
    try {
      player_link_->send(session_->goodbye());
    } catch (const std::exception&) {  // the server may be gone already
    }
  }
}

void Pitch::fail(const std::string& what) {
  const bool alive = server_->running();
  throw PitchFailure("rcssserver (pid " + std::to_string(server_->pid()) + ", port " +
                     std::to_string(server_->port()) + ") " + what + (alive ? "" : "; it has exited") +
                     "; its log ends:\n" + server_->log_tail());
}

void Pitch::start(const PitchSettings& s) {
  opponents_.clear();
  helios_attacker_.reset();
  attacker_unum_ = s.helios_attacker ? 11 : 1;
  player_link_.reset();
  trainer_.reset();
  session_.reset();
  server_.reset();
  trainer_owes_done_ = player_think_pending_ = fresh_view_ = false;
  time_ = -1;
  {
    const rcss::PrivateNetwork::Scope inside(s.network.get());  // the server and both sockets
    server_ = std::make_unique<rcss::ServerProcess>(s.server, rcss::free_base_port(), s.dir);
    trainer_ =
        std::make_unique<rcss::Connection>("127.0.0.1", static_cast<std::uint16_t>(server_->port() + 1));
    player_link_ = std::make_unique<rcss::Connection>("127.0.0.1", server_->port());
  }
  session_ = std::make_unique<rcss::Session>(*idle_engine_, s.player);
  const auto deadline = Clock::now() + s.startup;
  // The trainer first: (init ok), then ear and eye on.
  bool joined = false;
  while (!joined) {
    if (Clock::now() > deadline || !server_->running()) fail("did not answer the trainer's init");
    if (stop_) throw Interrupted("interrupted while starting rcssserver");
    trainer_->send(rcss::trainer_init_command(19));
    for (auto r = trainer_->receive(200ms); r; r = trainer_->receive(50ms)) {
      const rcss::Message& m = trainer_decoder_.decode(*r);
      if (m.kind == Kind::Error) fail("refused the trainer: " + std::string(m.text));
      if ((joined = m.kind == Kind::Init)) break;
    }
  }
  if (s.helios_attacker) join_dummies(attacker_unum_ - 1);
  trainer_->send(rcss::ear_command(true));
  trainer_->send(rcss::eye_command(true));
  // Then the player, until the trainer sees it on the pitch.
  View view;
  std::vector<std::string> out;
  auto next_hello = Clock::now();
  if (s.helios_attacker) join_helios_attacker(s);
  while (!s.helios_attacker && !view.player_seen) {
    if (Clock::now() > deadline)
      fail("did not take the player within " + std::to_string(s.startup.count()) + " ms");
    if (!session_->connected() && Clock::now() >= next_hello) {
      player_link_->send(session_->hello());
      next_hello = Clock::now() + 300ms;
    }
    if (session_->refused()) fail("refused the player: " + *session_->refused());
    if (!pump(view, out)) continue;
    last_view_ = view;
    if (view.player_seen) break;
    idle_cycle(view);
  }
  join_opponents(s);
  spdlog::debug("rcssserver pid {} ready on port {}", server_->pid(), server_->port());
  if (s.on_start) s.on_start(*server_);
}

void Pitch::idle_cycle(View& view) {
  std::vector<std::string> out;
  if (player_think_pending_) {
    session_->handle("(think)", out);
    for (const std::string& c : out) player_link_->send(c);
    player_think_pending_ = false;
  }
  answer();
  out.clear();
  pump(view, out);
  last_view_ = view;
}

// Idle cycles until `joined` holds for the trainer's view: `p` must stay alive and join in time.
void Pitch::await(HeliosPlayer& p, const std::function<bool(const View&)>& joined) {
  const auto deadline = Clock::now() + settings_.startup;
  View view = last_view_;
  while (!joined(view)) {
    if (!p.running()) fail(p, "ended before it joined");
    if (Clock::now() > deadline)
      fail(p, "did not join within " + std::to_string(settings_.startup.count()) + " ms");
    idle_cycle(view);
  }
}

void Pitch::join_opponents(const PitchSettings& s) {
  for (int unum = 1; unum <= s.opposition.count(); ++unum) {
    {
      const rcss::PrivateNetwork::Scope inside(s.network.get());  // its socket with the server's
      opponents_.push_back(start_opponent(s.opposition, unum, server_->port(), server_->dir()));
    }
    await(*opponents_.back(), [unum](const View& v) {
      return std::any_of(v.opponents.begin(), v.opponents.end(),
                         [&](const Seen& p) { return p.unum == unum; });
    });
  }
}

// Clients that join our team and leave at once: rcssserver numbers players in the order they join
// and never gives a number again, so the next player of ours gets number count + 1. Done before
// the trainer's eye is on, when the server waits for nobody.
void Pitch::join_dummies(int count) {
  for (int k = 0; k < count; ++k) {
    std::unique_ptr<rcss::Connection> link;
    {
      const rcss::PrivateNetwork::Scope inside(settings_.network.get());
      link = std::make_unique<rcss::Connection>("127.0.0.1", server_->port());
    }
    const auto deadline = Clock::now() + settings_.startup;
    bool joined = false;
    while (!joined) {
      if (Clock::now() > deadline || !server_->running()) fail("did not take a stand-in player");
      link->send("(init " + settings_.player.team + " (version 19))");
      for (auto r = link->receive(200ms); r && !joined; r = link->receive(20ms))
        joined = r->rfind("(init ", 0) == 0;
    }
    link->send("(bye)");
  }
}

void Pitch::join_helios_attacker(const PitchSettings& s) {
  {
    const rcss::PrivateNetwork::Scope inside(s.network.get());
    helios_attacker_ = std::make_unique<HeliosPlayer>(s.opposition.helios, s.player.team, false, "attacker",
                                                      server_->port(), server_->dir());
  }
  await(*helios_attacker_, [](const View& v) { return v.player_seen; });
}

void Pitch::fail(const HeliosPlayer& o, const std::string& what) {
  throw PitchFailure(o.name() + ", an opponent on the rcssserver of port " + std::to_string(server_->port()) +
                     ", " + what + "; its output ends:\n" + o.log_tail());
}

std::vector<pid_t> Pitch::opponent_pids() const {
  std::vector<pid_t> pids;
  for (const auto& o : opponents_) pids.push_back(o->pid());
  return pids;
}

void Pitch::check_opponents() {
  for (const auto& o : opponents_)
    if (!o->running()) fail(*o, "has exited");
  if (helios_attacker_ && !helios_attacker_->running()) fail(*helios_attacker_, "has exited");
}

// The ball, within the attacker's reach a cycle ago, gained speed or turned more than the decay
// and the noise explain: it kicked (or tackled) it.
bool Pitch::kicked_by_attacker(const View& before, const View& now, double decay) const {
  if (std::hypot(before.ball_x - before.player_x, before.ball_y - before.player_y) >
      session_->world().kickable_area() + 0.2)
    return false;
  const double ex = before.ball_vx * decay, ey = before.ball_vy * decay;
  return std::hypot(now.ball_vx - ex, now.ball_vy - ey) > 0.1;
}

bool Pitch::opponent_holds_ball(const View& view) const {
  const double reach = session_->world().kickable_area();  // no coach: everyone plays the default type
  return std::any_of(view.opponents.begin(), view.opponents.end(), [&](const Seen& p) {
    return std::hypot(p.x - view.ball_x, p.y - view.ball_y) <= reach;
  });
}

// Reads datagrams from both links until a cycle is complete: in synch mode the trainer's and
// (once joined) the player's (think) have come, the player's think left for the caller; in
// real time a see_global. False when `startup` polling found nothing yet.
bool Pitch::pump(View& view, std::vector<std::string>& out) {
  calls_.clear();
  call_texts_.clear();
  const bool starting = !view.player_seen && time_ < 0;
  for (;;) {
    if (stop_) throw Interrupted("interrupted");
    const bool complete =
        synch_ ? trainer_owes_done_ && (player_think_pending_ || !session_->connected()) : fresh_view_;
    if (complete) {
      fresh_view_ = false;
      time_ = view.time;
      return true;
    }
    pollfd fds[2] = {{trainer_->native_handle(), POLLIN, 0}, {player_link_->native_handle(), POLLIN, 0}};
    const auto wait = starting ? 100ms : settings_.watchdog;
    const int r = ::poll(fds, 2, static_cast<int>(wait.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) fail("could not be polled");
    if (r == 0) {
      if (starting && server_->running()) return false;
      fail("sent nothing for " + std::to_string(wait.count()) + " ms");
    }
    if (fds[0].revents) {
      if (const auto d = trainer_->receive(0ms)) {
        const rcss::Message& m = trainer_decoder_.decode(*d);
        if (m.kind == Kind::Think)
          trainer_owes_done_ = true;
        else if (m.kind == Kind::Hear && m.hear.sender == rcss::Hear::Sender::Referee &&
                 m.hear.referee.changes_mode) {
          rcss::RefereeCall c = m.hear.referee;
          call_texts_.emplace_back(c.text);
          c.text = {};
          calls_.push_back(c);
        } else if (m.kind == Kind::SeeGlobal) {
          view.time = m.time;
          view.player_seen = false;
          view.opponents.clear();
          fresh_view_ = true;
          for (const rcss::SeenObject& o : m.objects) {
            if (o.type == rcss::SeenObject::Type::Ball) {
              view.ball_x = o.x;
              view.ball_y = o.y;
              view.ball_vx = o.vx;
              view.ball_vy = o.vy;
            } else if (o.type == rcss::SeenObject::Type::Player && o.unum == attacker_unum_ &&
                       o.team == settings_.player.team) {
              view.player_seen = true;
              view.player_x = o.x;
              view.player_y = o.y;
              view.player_body = o.body_direction;
            } else if (o.type == rcss::SeenObject::Type::Player && o.team == kOpponentTeam) {
              view.opponents.push_back({o.unum, o.x, o.y});
            }
          }
        } else if (m.kind == Kind::Error) {
          spdlog::warn("rcssserver port {}: trainer command refused: {}", server_->port(), m.text);
        }
      }
    }
    if (fds[1].revents) {
      if (const auto d = player_link_->receive(0ms)) {
        if (synch_ && *d == "(think)") {
          player_think_pending_ = true;
        } else {
          session_->handle(*d, out);
          for (const std::string& c : out) player_link_->send(c);
          sent_.insert(sent_.end(), out.begin(), out.end());  // real time: decided on sense_body
        }
      }
    }
  }
}

void Pitch::answer() {
  if (!trainer_owes_done_) return;
  trainer_->send(rcss::done_command());
  trainer_owes_done_ = false;
}

void Pitch::place(const Placement& p) {
  trainer_->send(rcss::change_mode_command("play_on"));
  trainer_->send(rcss::trainer_move_player(settings_.player.team, attacker_unum_, p.x, p.y, 0));
  for (std::size_t k = 0; k < p.opponents.size() && k < opponents_.size(); ++k)
    trainer_->send(rcss::trainer_move_player(kOpponentTeam, static_cast<int>(k) + 1, p.opponents[k].first,
                                             p.opponents[k].second, 180));
  trainer_->send(rcss::trainer_move_ball(p.ball_x, p.ball_y));
  trainer_->send(rcss::recover_command());
}

Truth Pitch::step(const std::vector<std::string>& commands) {
  for (const std::string& c : commands) player_link_->send(c);
  if (player_think_pending_) player_link_->send(rcss::done_command());
  player_think_pending_ = false;
  answer();
  std::vector<std::string> out;
  View view = last_view_;
  pump(view, out);
  last_view_ = view;
  ++cycles_;
  Truth t{view.player_x, view.player_y, view.player_body,
          view.ball_x,   view.ball_y,   session_->world().senses()};
  for (const rcss::RefereeCall& c : calls_) {
    t.goal = t.goal || (c.mode == rcss::PlayMode::Goal && c.side == rcss::Side::Left);
    t.play_stopped = t.play_stopped || stops_play(c);
  }
  return t;
}

EpisodeResult Pitch::play(const brain::Engine& engine, std::uint64_t seed, const CycleObserver& observer) {
  // `engine` lives only as long as this call: hand the player back the idle engine at the end.
  struct Idle {
    rcss::Session& session;
    const brain::Engine& engine;
    ~Idle() { session.play(engine, 0); }
  } idle{*session_, *idle_engine_};
  const EpisodeRules& rules = settings_.rules;
  const Placement at = start_placement(seed, settings_.opposition.start, static_cast<int>(opponents_.size()));
  EpisodeResult r;
  r.start_x = at.x;
  r.start_y = at.y;
  r.start_to_goal = r.closest_to_goal = to_goal(at.ball_x, at.ball_y);
  check_opponents();
  session_->play(engine, ga::mix_seed(seed, 0x706c6179));  // "play"
  place(at);
  const int start = time_;
  const auto counters = [this] {
    const rcss::SenseBody& b = session_->world().body();
    return std::pair{b.kick, b.kick + b.dash + b.turn};
  };
  const auto [kicks0, actions0] = counters();
  sent_.clear();
  int actions = actions0, last_action = start, held = 0;
  bool shot_under_way = false;
  const double decay = session_->world().ball_decay();
  std::vector<std::string> out;
  View view = last_view_, before;
  for (;;) {
    // The player decides for the cycle in hand, then the trainer lets the server step.
    if (player_think_pending_) {
      session_->handle("(think)", out);
      for (const std::string& c : out) player_link_->send(c);
      sent_.insert(sent_.end(), out.begin(), out.end());
      player_think_pending_ = false;
    }
    if (observer)
      observer({time_, time_ - start, session_.get(), &sent_, r.goals, view.player_x, view.player_y,
                view.ball_x, view.ball_y});
    sent_.clear();
    answer();
    out.clear();
    if (helios_attacker_) before = view;  // its kicks are seen in the change from the last view
    pump(view, out);
    last_view_ = view;
    ++cycles_;
    r.cycles = time_ - start;
    bool kicked = false;
    if (helios_attacker_) {  // no sense_body of its own: its kicks as the trainer sees them
      kicked = r.cycles > 1 && kicked_by_attacker(before, view, decay);  // not the placement's jump
      r.kicks += kicked ? 1 : 0;
      last_action = time_;  // and helios-base's player is never idle
    } else {
      const auto [kicks, now_actions] = counters();
      kicked = kicks - kicks0 > r.kicks;
      r.kicks = kicks - kicks0;
      if (now_actions != actions) {
        actions = now_actions;
        last_action = time_;
      }
    }
    check_opponents();
    r.closest_to_goal = std::min(r.closest_to_goal, to_goal(view.ball_x, view.ball_y));
    // A shot: the ball, just kicked, rolls far enough to cross the goal line inside the posts.
    const bool on_target =
        view.ball_vx > 0 && view.ball_x + view.ball_vx / (1 - decay) >= kGoalX &&
        std::abs(view.ball_y + view.ball_vy * (kGoalX - view.ball_x) / view.ball_vx) < rcss::kGoalHalfWidth;
    if (!on_target) {
      shot_under_way = false;
    } else if (kicked && !shot_under_way) {
      ++r.shots;
      shot_under_way = true;
    }
    bool replace = false;
    for (const rcss::RefereeCall& c : calls_) {
      if (c.mode == rcss::PlayMode::GoalieCatch) {  // only theirs can catch
        r.end = EpisodeEnd::Caught;
        return r;
      }
      if (c.mode == rcss::PlayMode::Goal && c.side == rcss::Side::Left) {
        if (++r.goals >= rules.target_goals) {
          r.end = EpisodeEnd::TargetGoals;
          return r;
        }
        replace = true;
      } else if (stops_play(c)) {
        if (rules.ball_out_ends) {
          r.end = EpisodeEnd::BallOut;
          return r;
        }
        replace = true;
      }
    }
    held = opponent_holds_ball(view) ? held + 1 : 0;
    if (!opponents_.empty() && held >= settings_.opposition.hold_cycles) {
      r.end = EpisodeEnd::Lost;
      return r;
    }
    if (settings_.opposition.half_field && view.ball_x < 0) {
      r.end = EpisodeEnd::OutOfHalf;
      return r;
    }
    if (r.cycles >= rules.max_cycles) {
      r.end = EpisodeEnd::TimeUp;
      return r;
    }
    if (time_ - last_action >= rules.idle_cycles) {
      r.end = EpisodeEnd::Idle;
      return r;
    }
    if (replace) place(at);  // kick-off again at once, without the 50 after-goal steps
  }
}

}  // namespace robocup
