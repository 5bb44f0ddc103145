#include "rcss/commands.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace rcss {

std::string format_number(double v) {
  if (!std::isfinite(v)) v = 0;
  v = std::round(v * 100.0) / 100.0;
  if (v == 0) v = 0;  // no "-0"
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 2);
  if (ec != std::errc{}) return "0";
  std::string_view s(buf.data(), static_cast<std::size_t>(end - buf.data()));
  while (s.back() == '0') s.remove_suffix(1);
  if (s.back() == '.') s.remove_suffix(1);
  return std::string(s);
}

namespace {

std::string call(std::string_view head, std::initializer_list<double> args) {
  std::string s = "(";
  s += head;
  for (double a : args) {
    s += ' ';
    s += format_number(a);
  }
  s += ')';
  return s;
}

}  // namespace

std::string init_command(std::string_view team, int version, bool goalie) {
  std::string s = "(init " + std::string(team) + " (version " + std::to_string(version) + ")";
  if (goalie) s += " (goalie)";
  return s + ")";
}
std::string reconnect_command(std::string_view team, int unum) {
  return "(reconnect " + std::string(team) + " " + std::to_string(unum) + ")";
}
std::string bye_command() { return "(bye)"; }
std::string turn_command(double moment) { return call("turn", {moment}); }
std::string turn_neck_command(double moment) { return call("turn_neck", {moment}); }
std::string dash_command(double power) { return call("dash", {power}); }
std::string dash_command(double power, double direction) { return call("dash", {power, direction}); }
std::string kick_command(double power, double direction) { return call("kick", {power, direction}); }
std::string move_command(double x, double y) { return call("move", {x, y}); }
std::string catch_command(double direction) { return call("catch", {direction}); }
std::string tackle_command(double direction, bool foul) {
  std::string s = call("tackle", {direction});
  if (foul) s.insert(s.size() - 1, " on");
  return s;
}
std::string change_view_command(std::string_view width) { return "(change_view " + std::string(width) + ")"; }
std::string attentionto_command(int unum) {
  return unum > 0 ? "(attentionto our " + std::to_string(unum) + ")" : "(attentionto off)";
}

std::string say_command(std::string_view message) {
  std::string m(message.substr(0, kMaxCommand - 9));
  // Quoted, rcssserver takes anything but a quote (librcsc's alphabet has ' ', '(' and ')').
  for (char& c : m)
    if (c == '"' || c == '\0') c = '_';
  return "(say \"" + m + "\")";
}
std::string done_command() { return "(done)"; }
std::string gaussian_see_command() { return "(gaussian_see)"; }

std::string trainer_init_command(int version) { return "(init (version " + std::to_string(version) + "))"; }
std::string eye_command(bool on) { return on ? "(eye on)" : "(eye off)"; }
std::string ear_command(bool on) { return on ? "(ear on)" : "(ear off)"; }
std::string trainer_move_ball(double x, double y) {
  return "(move (ball) " + format_number(x) + " " + format_number(y) + ")";
}
std::string trainer_move_ball(double x, double y, double vx, double vy) {
  return "(move (ball) " + format_number(x) + " " + format_number(y) + " 0 " + format_number(vx) + " " +
         format_number(vy) + ")";
}
std::string trainer_move_player(std::string_view team, int unum, double x, double y, double body) {
  return "(move (player " + std::string(team) + " " + std::to_string(unum) + ") " + format_number(x) + " " +
         format_number(y) + " " + format_number(body) + " 0 0)";
}
std::string change_mode_command(std::string_view mode) { return "(change_mode " + std::string(mode) + ")"; }
std::string recover_command() { return "(recover)"; }

bool valid_team_name(std::string_view team) {
  if (team.empty() || team.size() > 15) return false;
  for (char c : team)
    if (!((c >= '+' && c <= '_') || (c >= 'a' && c <= 'z'))) return false;
  return true;
}

}  // namespace rcss
