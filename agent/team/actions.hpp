// What a team player does with its body and the ball: the moves and kicks every role is made
// of, and what a player remembers of its own play from one cycle to the next.
#pragma once

#include <cstdint>
#include <string>

#include "rcss/session.hpp"
#include "team/situation.hpp"

namespace team {

inline constexpr double kStaminaReserve = 3000;  // above effort_dec_thr * stamina_max (2400)

// What the player did this cycle (counted for the match summary).
enum class Duty : std::uint8_t {
  Setup,
  Search,
  Chaser,
  Receiver,
  Cover,
  Mark,
  Support,
  Keeper,
  Taker,
  KeepAway,
  Frozen  // by its own tackle: rcssserver ignores its body commands
};

struct TacticsStats {
  int chaser = 0, receiver = 0, cover = 0, mark = 0, support = 0, keeper = 0, taker = 0, keep_away = 0,
      search = 0, catch_tries = 0, tackles = 0, kicks = 0, kicks_in_two = 0, dribbles = 0, passes = 0,
      holds = 0, clears = 0, shots = 0, fouls = 0, frozen = 0;  // kicks: the tactics' own
};

// A player's memory of its own play.
struct Memory {
  Duty duty = Duty::Setup;
  int catch_ban = 0;          // cycles until the goalkeeper may try to catch again
  int laid_step = -2;         // the step of the last kick that laid the ball for a second
  int set_kick_step = -1000;  // the step of this player's last set-play kick
  int dribble_until = -1;     // the step by which this player meets its dribbled ball
  std::string mode;           // the referee's last call, and the cycle it came
  int mode_start = 0;
  int attention = -1;  // the teammate last listened to (attentionto), 0 none
  struct PassPlayed {  // this player's last pass, to be said
    int step = -1, receiver = 0;
    Spot at, ball, velocity;  // ours: the receive point, and the ball as kicked
  } pass;
  TacticsStats stats;
  void count(Duty d);
};

struct Kick {
  double speed;             // the ball's departure speed that way (0: one kick cannot send it that way)
  double power, direction;  // the command
  bool exact;               // false: one kick cannot send the ball that way at the speed asked
};
// The kick that makes the ball leave toward `dir` (degrees off the body) at `speed` metres a
// cycle, or as fast as one kick can send it that way.
Kick plan_kick(const Situation& s, double dir, double speed);
void kick_to(const Situation& s, double dir, double speed, rcss::Commands& out);
// Where this player's body is next cycle if it does not dash (it moves by its velocity).
Spot next_place(const Situation& s);
// Kick the ball toward `to` at `speed`, in two kicks when one falls well short and nobody can
// get at the ball meanwhile.
void kick_well(const Situation& s, Memory& m, Spot to, double speed, rcss::Commands& out);

// Run to where the rolling ball can first be reached: without turning if that is sooner.
void go_to_ball(const Situation& s, rcss::Commands& out, double power);
// Run toward `dir` (relative to the body), turning first only beyond kRunAngle.
void run(double dir, double power, rcss::Commands& out);
void face_centre(const Situation& s, rcss::Commands& out);
// Go to `spot` and, once within `close` of it, face the ball.
void hold(const Situation& s, Spot spot, rcss::Commands& out, double close);
// Tackle the ball upfield when it fails at most `fails` of the time (and, `contested`, an
// opponent is at the ball and the push gains enough).
bool tackle(const Situation& s, Memory& m, rcss::Commands& out, double fails, bool contested = true);
// How hard this cycle's dashes may be, for the half's stamina.
double dash_limit(const Situation& s);

}  // namespace team
