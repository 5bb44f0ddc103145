#include "rcss/say.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace rcss::say {
namespace {

// librcsc's alphabet, in its order: a character's index is its digit.
constexpr std::string_view kAlphabet =
    "abcdefghijklmnopqrstuvwxyz"
    "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
    " ().+-*/?<>_"
    "0123456789";
constexpr std::int64_t kBase = static_cast<std::int64_t>(kAlphabet.size());  // 74

constexpr std::array<int, 256> digit_table() {
  std::array<int, 256> t{};
  t.fill(-1);
  for (std::size_t i = 0; i < kAlphabet.size(); ++i)
    t[static_cast<unsigned char>(kAlphabet[i])] = static_cast<int>(i);
  return t;
}
constexpr std::array<int, 256> kDigit = digit_table();

// `value` as `length` digits, most significant first (it fits: callers pack at most 31 bits in 5).
std::string digits(std::int64_t value, std::size_t length) {
  std::string out(length, kAlphabet[0]);
  for (std::size_t i = length; i-- > 0; value /= kBase)
    out[i] = kAlphabet[static_cast<std::size_t>(value % kBase)];
  return out;
}

std::optional<std::int64_t> number(std::string_view text) {
  std::int64_t v = 0;
  for (const char c : text) {
    const int d = kDigit[static_cast<unsigned char>(c)];
    if (d < 0) return std::nullopt;
    v = v * kBase + d;
  }
  return v;
}

// rint, as librcsc rounds: to nearest, ties to even.
std::int32_t round_to_int(double v) { return static_cast<std::int32_t>(std::rint(v)); }

// 10 bits of x over [-52.5, 52.5], 9 of y over [-34, 34].
std::int32_t pos_bits(const Point& p) {
  const double x = (std::clamp(p.x, -52.5, 52.5) + 52.5) * (1023.0 / 105.0);
  const double y = (std::clamp(p.y, -34.0, 34.0) + 34.0) * (511.0 / 68.0);
  return (round_to_int(x) << 9) | round_to_int(y);
}
Point pos_of(std::int32_t bits) {
  return {((bits >> 9) & 0x3FF) * (105.0 / 1023.0) - 52.5, (bits & 0x1FF) * (68.0 / 511.0) - 34.0};
}

// A sign bit and 5 bits of magnitude over [0, max].
std::int32_t speed_bits(double v, double max) {
  return (v < 0.0 ? 1 << 5 : 0) | round_to_int(std::min(std::abs(v), max) * (31.0 / max));
}
double speed_of(std::int32_t bits, double max) {
  const double v = (bits & 0x1F) * (max / 31.0);
  return (bits >> 5) & 1 ? -v : v;
}

std::string ball_digits(const Ball& b, double max) {
  const std::int32_t bits =
      (pos_bits(b.pos) << 12) | (speed_bits(b.vel.x, max) << 6) | speed_bits(b.vel.y, max);
  return digits(bits, 5);
}
std::optional<Ball> ball_of(std::string_view five, double max) {
  const auto v = number(five);
  if (!v) return std::nullopt;
  const auto bits = static_cast<std::int32_t>(*v);
  return Ball{pos_of(bits >> 12), {speed_of(bits >> 6, max), speed_of(bits, max)}};
}

// A line as one character: its place between two x, in 73 steps.
std::string line_part(char header, double x, double from, double to) {
  const double rate =
      (std::clamp(x, std::min(from, to), std::max(from, to)) - std::min(from, to)) / std::abs(to - from);
  return {header, kAlphabet[static_cast<std::size_t>(round_to_int(rate * (kBase - 1)))]};
}
std::optional<double> rate_of(char c) {
  const int d = kDigit[static_cast<unsigned char>(c)];
  if (d < 0) return std::nullopt;
  return static_cast<double>(d) / static_cast<double>(kBase - 1);
}

}  // namespace

std::string ball_part(const Ball& ball, double ball_speed_max) {
  return "b" + ball_digits(ball, ball_speed_max);
}

std::optional<std::string> pass_part(const Pass& pass, double ball_speed_max) {
  if (pass.receiver < 1 || pass.receiver > 11) return std::nullopt;
  const std::int64_t receiver =
      (static_cast<std::int64_t>(pos_bits(pass.receive_point)) << 4) | pass.receiver;
  return "p" + digits(receiver, 4) + ball_digits(pass.ball, ball_speed_max);
}

std::optional<std::string> offside_line_part(double x) {
  if (x < 10.0) return std::nullopt;
  return line_part('o', x, 10.0, 52.0);
}

std::optional<std::string> defense_line_part(double x) {
  if (x > -10.0) return std::nullopt;
  return line_part('d', x, -52.0, -10.0);
}

Heard decode(std::string_view m, double ball_speed_max) {
  Heard h;
  for (std::size_t at = 0; at < m.size();) {
    const std::string_view rest = m.substr(at);
    std::size_t used = 0;
    if (rest[0] == 'b' && rest.size() >= 6) {
      if (const auto b = ball_of(rest.substr(1, 5), ball_speed_max)) {
        h.ball = b;
        used = 6;
      }
    } else if (rest[0] == 'p' && rest.size() >= 10) {
      const auto receiver = number(rest.substr(1, 4));
      const auto b = ball_of(rest.substr(5, 5), ball_speed_max);
      const int unum = receiver ? static_cast<int>(*receiver & 0xF) : 0;
      if (b && unum >= 1 && unum <= 11) {
        h.pass = Pass{unum, pos_of(static_cast<std::int32_t>(*receiver >> 4)), *b};
        h.ball = b;
        used = 10;
      }
    } else if ((rest[0] == 'o' || rest[0] == 'd') && rest.size() >= 2) {
      if (const auto rate = rate_of(rest[1])) {
        // librcsc reads a defence line as 52 + 42 * rate, which its own encoder never meant.
        (rest[0] == 'o' ? h.offside_line : h.defense_line) =
            rest[0] == 'o' ? 10.0 + 42.0 * *rate : -52.0 + 42.0 * *rate;
        used = 2;
      }
    }
    if (used == 0) break;
    at += used;
    h.understood = at;
  }
  return h;
}

}  // namespace rcss::say
