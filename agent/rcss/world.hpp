// The player's world model: its pose (localised from each see, predicted between sees from
// sense_body and the commands sent), the ball (seen, or remembered with its age), the play
// mode, and the percept the fuzzy engine decides on (thesis 4.3.1).
#pragma once

#include <algorithm>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/localise.hpp"
#include "rcss/messages.hpp"
#include "skills/body.hpp"

namespace rcss {

inline constexpr std::size_t kLookSectors = 36;  // 10-degree directions of WorldModel::looked_at

struct WorldConfig {
  int ball_memory = 3;      // cycles a ball out of sight is still believed where predicted
  int opponent_memory = 3;  // cycles an opponent out of sight is believed where last seen
  double max_goal_sd = 10;  // metres: a vaguer position estimate makes the goal "unseen"
};

// A player type's parameters (rcssserver's default type 0 unless told).
struct PlayerPhysics {
  double decay = 0.4, inertia_moment = 5, size = 0.3, kickable_margin = 0.7;
  double dash_power_rate = 0.006, effort_max = 1, speed_max = 1.05;
  double catch_stretch = 1;  // catchable_area_l_stretch: a goalie's catch reaches this much further
  // The speed that full-power dashes settle at, in metres a cycle.
  double top_speed() const { return std::min(speed_max, 100 * dash_power_rate * effort_max / (1 - decay)); }
};

// rcssserver's tackle: it reaches a ball up to `dist` ahead of the body (`back_dist` behind) and
// `width` aside, and fails with probability (ahead / dist)^exponent + (aside / width)^exponent.
// A foul tackle (v14+) of a ball within an opponent's kicking reach fails with foul_exponent
// in place of the exponent.
struct TackleParams {
  double dist = 2, back_dist = 0, width = 1.25, exponent = 6, foul_exponent = 10;
  // The chance that a tackle takes a ball `ahead` metres in front of the body and `aside` off it.
  double chance(double ahead, double aside, bool foul = false) const;
};

// The type parameters in a server_param or player_type message, over `fallback`'s.
PlayerPhysics read_physics(const Message& m, PlayerPhysics fallback = {});

struct Estimate {
  bool valid = false;  // localised at least once since the last teleport
  double x = 0, y = 0;
  double body = 0;  // global body direction, degrees
  double neck = 0;  // head relative to body (sense_body head_angle)
  double sd_position = 1e3, sd_head = 180;
  int last_fix = -1;  // step of the last see-based fix
  double head() const { return normalize_deg(body + neck); }
};

struct BallMemory {
  bool known = false;
  int seen_step = -1;                   // step of the last sighting (or of what a teammate said)
  int heard_from = 0;                   // the teammate whose say it was, 0 when seen
  double distance = 0, direction = 0;   // as seen then, direction relative to the head
  double x = 0, y = 0, vx = 0, vy = 0;  // global, when the pose was known
  bool global = false;
};

struct Spot {
  double x = 0, y = 0;  // global, metres
};

// A pass a teammate said it played (librcsc's pass part): to whom, and where it is met.
struct HeardPass {
  int step = -1;  // when it was said (the cycle before it was heard); -1: none heard
  int from = 0, receiver = 0;
  double x = 0, y = 0;  // the receive point, global
};

// Our offside line (their last defender's x, in our team's frame) as a teammate said it.
struct HeardLine {
  int step = -1;  // -1: none heard
  double x = 0;
};

// A teammate (or an opponent) as last seen, by uniform number.
struct Mate {
  int seen_step = -1;  // never seen
  Spot at;
  int tackling_step = -1;  // the last see that showed it frozen by its tackle
  int body_step = -1;      // the last see that showed where its body faces (near enough to tell)
  double body = 0;         // global body direction then, degrees
};

class WorldModel {
 public:
  explicit WorldModel(WorldConfig config = {});

  void apply(const Message& m);  // any decoded server message
  void set_noise(SeeNoise kind) { noise_.kind = kind; }
  void set_team(std::string_view team) { team_.assign(team); }  // to know teammates in sees
  // Commands sent this cycle, for the prediction.
  void sent_turn(double moment) { pending_turn_ = moment; }
  void sent_move(double x, double y);
  // A kick (power, direction off the body) of the ball within reach: the ball is believed to
  // roll as the kick sends it, so that a player that loses sight of it after kicking it does
  // not follow its old roll.
  void sent_kick(double power, double direction);
  // The last sense_body's move count says that the move sent before it was not carried out: a
  // player frozen by its tackle or a foul ignores every body command, moves included.
  bool move_ignored() const { return move_ignored_; }
  // Cycles that this player's last tackle still holds it (rcssserver ignores its body commands
  // till then), and whether the referee has shown it a card.
  int frozen() const { return last_body_.tackle_expires; }
  bool booked() const { return last_body_.booked; }

  skills::Senses senses() const;

  Side side() const { return side_; }
  int unum() const { return unum_; }
  RefereeCall play_mode() const {
    RefereeCall c = mode_;
    c.text = mode_text_;  // the decoder's text is gone by now
    return c;
  }
  int time() const { return time_; }
  int step() const { return step_; }
  double speed() const { return last_body_.speed; }
  // The last sense_body's command counters (its text views are not kept).
  const SenseBody& body() const { return last_body_; }
  const Estimate& pose() const { return pose_; }
  const BallMemory& ball() const { return ball_; }
  const HeardPass& heard_pass() const { return pass_; }
  const HeardLine& heard_offside_line() const { return offside_line_; }
  const Fix& last_fix() const { return fix_; }
  const NoiseModel& noise() const { return noise_; }
  const PlayerPhysics& physics() const { return physics_; }
  double kickable_area() const { return physics_.size + physics_.kickable_margin + ball_size_; }
  // Metres a cycle of ball acceleration per unit of kick power for the ball where it is now:
  // rcssserver weakens kick_power_rate the further the ball lies from the body's front and
  // centre (1 - 0.25 dir_diff / 180 - 0.25 gap / kickable_margin).
  double kick_rate() const;
  // The same for a ball `distance` metres away, `direction` degrees off the body.
  double kick_rate(double distance, double direction) const;
  double ball_accel_max() const { return ball_accel_max_; }
  double ball_speed_max() const { return ball_speed_max_; }
  double ball_decay() const { return ball_decay_; }
  const TackleParams& tackle() const { return tackle_; }
  // The default player type (type 0), and of the types the server sent, the fastest: what an
  // opponent of unknown type may be.
  const PlayerPhysics& default_type() const { return types_[0]; }
  const PlayerPhysics& fastest_type() const;
  // The widest kicking reach (player_size + kickable_margin + ball_size) of the types the server
  // sent: what an opponent of unknown type may reach.
  double widest_kick_reach() const;
  double goal_x() const { return side_ == Side::Right ? -kPitchHalfLength : kPitchHalfLength; }
  // Steps since the ball was last seen, or -1 if never.
  int ball_age() const { return ball_.known ? step_ - ball_.seen_step : -1; }
  // Say parts are in the sayer's team's frame (own goal at negative x); ours is the server's.
  double team_frame() const { return side_ == Side::Right ? -1 : 1; }
  // Where the ball is believed to be now (global, rolled on with the server's decay), if it was
  // ever seen with a known pose.
  std::optional<Spot> ball_now() const;
  // The teammate with uniform number `unum` (1-11) as last seen with a known pose.
  const Mate& mate(int unum) const {
    return mates_[static_cast<std::size_t>(unum < 0 || unum > 11 ? 0 : unum)];
  }
  // The opponent with uniform number `unum` (1-11) as last seen with a known pose: the server
  // names players within unum_far_length (20 m by default).
  const Mate& opponent(int unum) const {
    return opponents_[static_cast<std::size_t>(unum < 0 || unum > 11 ? 0 : unum)];
  }
  // The players of unknown team seen in the last see within visible_distance (3 m) but outside
  // the view cone, where the server sends them as (P), and the step of that see (global).
  const std::vector<Spot>& close_players() const { return close_; }
  int close_step() const { return close_step_; }
  // The opponents seen without a number (beyond unum_far_length) that could not be taken for
  // one seen before, each as last seen: kept until a see's cone covers the place again
  // without them, or for kUnnamedMemory cycles. An opponent never within 20 m is only here.
  static constexpr int kUnnamedMemory = 30;
  const std::vector<Mate>& unnamed_opponents() const { return unnamed_; }
  // Which side was last seen with the ball within kicking reach (the referee's back-pass rule
  // forbids a goalkeeper to catch a teammate's pass).
  enum class Touch : std::uint8_t { Unknown, Mate, Opponent };
  Touch last_touch() const { return last_touch_; }
  int half_time_cycles() const { return half_time_; }  // <= 0: no halves
  // A goalie's catch (rcssserver's heterogeneous goalie): certain for a ball within
  // catchable_area_l * (2 - stretch) ahead, less likely further out, and never beyond
  // catchable_area_l * stretch, where stretch is its type's catchable_area_l_stretch.
  double catchable_length() const { return catchable_length_ * (2 - physics_.catch_stretch); }
  double catchable_length_max() const { return catchable_length_ * physics_.catch_stretch; }
  double stamina() const { return last_body_.stamina; }
  const std::string& view_width() const { return view_width_; }  // the last sense_body's
  // Degrees of the view cone a see shows at `width` ("narrow", "normal", "wide"): rcssserver's
  // synch see, which v18+ players are switched to, shows 2/3, 4/3 and 2 of visible_angle.
  double view_angle(std::string_view width) const;
  // The step at which the global direction `dir` (degrees) from this player was last inside
  // a see's view cone, in 10-degree sectors; -1 if never. Players there are no older.
  int looked_at(double dir) const;

 private:
  void on_params(const Message& m);
  void on_sense_body(const SenseBody& b);
  void on_see(const Message& m);
  void see_ball(const SeenObject& o);
  void hear_mate(const Hear& h);
  void ball_relative(double& distance, double& direction) const;
  double shot_direction() const;
  void nearest_opponent(brain::Percept& p) const;
  void see_player(const SeenObject& o, Mate& m) const;
  // Whether the player was taken for one of `team` seen before.
  bool see_unnamed(const SeenObject& o, std::array<Mate, 12>& team) const;
  void keep_unnamed(const std::vector<Mate>& fresh);
  void see_touch(const Message& m);

  WorldConfig config_;
  NoiseModel noise_;
  PlayerPhysics physics_;
  std::array<PlayerPhysics, 32> types_{};
  int type_ = 0, types_sent_ = 1;
  double ball_size_ = 0.085, ball_decay_ = 0.94;
  TackleParams tackle_;
  double kick_power_rate_ = 0.027, ball_accel_max_ = 2.7, ball_speed_max_ = 3;
  int half_time_ = 3000;
  double catchable_length_ = 1.2;
  std::string team_, view_width_ = "normal";
  std::array<Mate, 12> mates_{}, opponents_{};
  std::vector<Spot> close_;
  int close_step_ = -1;
  std::vector<Mate> unnamed_;
  double visible_angle_ = 90;
  std::array<int, kLookSectors> looked_{};
  Touch last_touch_ = Touch::Unknown;
  Side side_ = Side::None;
  int unum_ = 0;
  void set_mode(const RefereeCall& call);
  void place_ball(const RefereeCall& call);

  RefereeCall mode_;
  std::string mode_text_;
  int time_ = 0, step_ = -1, kicked_step_ = -1;
  Estimate pose_;
  BallMemory ball_;
  HeardPass pass_;
  HeardLine offside_line_;
  Fix fix_;
  SenseBody last_body_;
  bool have_body_ = false;
  double pending_turn_ = 0;
  bool pending_move_ = false, move_ignored_ = false;
  double move_x_ = 0, move_y_ = 0;
};

}  // namespace rcss
