// The player's protocol logic without the network: one server datagram in, the datagrams to
// send back out. It keeps the world model, decides with the rule set through the Table 2
// skills once per cycle (on (think) in synch mode, on sense_body otherwise), sends at most
// one body command (turn, dash, kick, move) per cycle and ends each synch cycle with (done).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rcss/commands.hpp"
#include "rcss/messages.hpp"
#include "rcss/world.hpp"
#include "skills/player.hpp"

namespace rcss {

struct SessionConfig {
  std::string team = "FuzzySoccer";
  int version = 19;
  bool goalie = false;
  int reconnect_unum = 0;             // > 0: (reconnect TEAM UNUM) instead of init
  double start_x = -10, start_y = 0;  // place before kick-off, own-half coordinates
  // Dash and kick in the skill's direction. Off by default: as in the thesis the player turns
  // and then dashes or kicks straight ahead.
  bool directional = false;
  bool gaussian_see = false;  // ask a v19 server for gaussian see noise
  skills::DefaultAction default_action = skills::DefaultAction::Hunt3;  // thesis: Random Turn
  std::uint64_t seed = 1;
  WorldConfig world;
};

// The skills' body on rcssserver: records the one body command of this cycle (the first
// asked for wins), turning moments corrected for the player's speed.
class Commands : public skills::Body {
 public:
  Commands(bool directional, double inertia, double speed)
      : directional_(directional), inertia_(inertia), speed_(speed) {}
  bool directional() const override { return directional_; }
  void turn(double direction) override;
  void dash(double direction, double power) override;
  void kick(double direction, double power) override;
  void kick_at(double direction, double power);      // in `direction` even when not directional
  void dash_at(double direction, double power);      // likewise (sideways and back dashes are slower)
  void catch_ball(double direction);                 // goalkeepers only
  void tackle(double direction, bool foul = false);  // push the ball toward `direction` (v12+)
  void turn_neck(double moment);                     // besides the body command
  void change_view(std::string_view width);          // likewise: narrow | normal | wide
  void say(std::string_view message);                // likewise: to every player within earshot
  void attend(int unum);                             // likewise: attentionto (0: off)
  // From now on this cycle's dashes are at most `power` strong (a team player saving stamina).
  void limit_dash(double power) { dash_limit_ = std::clamp(power, 0.0, 100.0); }
  const std::optional<std::string>& command() const { return command_; }
  const std::optional<std::string>& neck() const { return neck_; }
  const std::optional<std::string>& view() const { return view_; }
  const std::optional<std::string>& said() const { return say_; }
  const std::optional<std::string>& attention() const { return attention_; }
  double moment() const { return moment_; }
  // This cycle's kick, if the body command is one: power and direction off the body.
  const std::optional<std::pair<double, double>>& kick() const { return kick_; }
  // How far this cycle's command turns the body (degrees; 0 unless it is a turn).
  double body_turn() const { return moment_ / (1 + inertia_ * speed_); }

 private:
  void set(std::string c) {
    if (!command_) command_ = std::move(c);
  }
  bool directional_;
  double inertia_, speed_, moment_ = 0, dash_limit_ = 100;
  std::optional<std::string> command_, neck_, view_, say_, attention_;
  std::optional<std::pair<double, double>> kick_;
};

// What a team player does besides its rule set (agent/team): where it stands before kick-offs
// and after goals, and the cycles it plays otherwise. Without tactics a session plays alone:
// it stands at SessionConfig's start and its rule set plays every cycle.
class Tactics {
 public:
  virtual ~Tactics() = default;
  // Where to (move ...) when the referee allows it, in own-half coordinates.
  virtual Spot kick_off_spot(const WorldModel& world) = 0;
  // Before the rule set: give this cycle's command and return true to take the cycle (set
  // plays, positioning, the goalkeeper), or false to let the rule set play it.
  virtual bool take(const WorldModel& world, Commands& out) = 0;
  // The rule set played and sent nothing this cycle (no rule fired, or its skill cannot act).
  virtual void idle(const WorldModel& world, Commands& out) = 0;
  // After the body command: where to turn the neck.
  virtual void look(const WorldModel& world, Commands& out) = 0;
};

struct SessionStats {
  int cycles = 0, decisions = 0, rule_kicks = 0, body_commands = 0, neck_commands = 0, says = 0, errors = 0,
      ignored = 0;
};

class Session {
 public:
  // `tactics`, when given, must outlive the session.
  Session(const brain::Engine& engine, SessionConfig config, Tactics* tactics = nullptr);

  std::string hello() const;  // init or reconnect
  // Handles one datagram; `out` is cleared and receives the commands to send, in order.
  void handle(std::string_view datagram, std::vector<std::string>& out);
  std::string goodbye() const { return bye_command(); }
  // From now on the player decides with `engine` (which must outlive the session), its hunt
  // actions seeded by `seed`: the trainer plays one evaluation after another this way.
  void play(const brain::Engine& engine, std::uint64_t seed);

  bool connected() const { return connected_; }
  bool finished() const { return finished_; }  // the referee called time_over
  // An error the server answered the init with (the player is not in the game).
  const std::optional<std::string>& refused() const { return refused_; }
  const WorldModel& world() const { return world_; }
  const SessionStats& stats() const { return stats_; }
  const skills::Player& player() const { return player_; }
  bool synch() const { return synch_ == 1; }

 private:
  void on_message(const Message& m, std::vector<std::string>& out);
  void on_sense_body(std::vector<std::string>& out);
  void decide(std::vector<std::string>& out);
  void note_once(std::string_view what, std::string_view detail);

  void send(Commands& c, std::vector<std::string>& out);

  SessionConfig config_;
  Tactics* tactics_;
  skills::Player player_;
  Decoder decoder_;
  WorldModel world_;
  bool connected_ = false, finished_ = false;
  std::optional<std::string> refused_;
  int synch_ = -1;  // -1 unknown, 0 no, 1 yes
  bool think_since_body_ = false;
  bool decided_this_step_ = false;
  std::string mode_text_;
  bool moved_in_mode_ = false;
  int move_retries_ = 0;  // moves sent again in this play mode
  SessionStats stats_;
  std::set<std::string> noted_;
};

}  // namespace rcss
