// Encoders for the commands a player (and the offline trainer) sends to rcssserver. Numbers
// are written with at most two decimals and no trailing zeros ("(dash 100)", "(turn 31.5)").
// Every encoder returns the command text without the NUL that Connection adds on sending.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rcss {

// rcssserver 19 crashes on a datagram of 8192 bytes or more (fixtures README): with the NUL,
// no command may be longer than this.
inline constexpr std::size_t kMaxCommand = 8190;

std::string format_number(double v);

// Player commands.
std::string init_command(std::string_view team, int version, bool goalie);
std::string reconnect_command(std::string_view team, int unum);
std::string bye_command();
std::string turn_command(double moment);
std::string turn_neck_command(double moment);  // may go with a body command in the same cycle
std::string dash_command(double power);
std::string dash_command(double power, double direction);  // v13+ servers
std::string kick_command(double power, double direction);
std::string move_command(double x, double y);
std::string catch_command(double direction);  // goalkeeper, direction relative to the body
// v12+: the ball is pushed toward `direction`; a `foul` (v14+) of an opponent at the ball
// succeeds more often and then holds neither the tackler nor, for foul_cycles, the opponent,
// but the referee may call it.
std::string tackle_command(double direction, bool foul = false);
std::string change_view_command(std::string_view width);  // narrow | normal | wide
std::string say_command(std::string_view message);
// Listen to teammate `unum` above the others (one is heard a cycle); 0: to none in particular.
std::string attentionto_command(int unum);
std::string done_command();
std::string gaussian_see_command();

// Offline trainer commands.
std::string trainer_init_command(int version);
std::string eye_command(bool on);
std::string ear_command(bool on);
std::string trainer_move_ball(double x, double y);
std::string trainer_move_ball(double x, double y, double vx, double vy);  // rolling, metres per cycle
std::string trainer_move_player(std::string_view team, int unum, double x, double y, double body);
std::string change_mode_command(std::string_view mode);
std::string recover_command();  // every player's stamina back to full

// Whether the server accepts a team name: 1..15 characters in '+'..'_' or 'a'..'z'.
bool valid_team_name(std::string_view team);

}  // namespace rcss
