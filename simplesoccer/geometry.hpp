#pragma once
// Cells, sides and angle conventions shared by the whole simulator.
//
// Coordinates: x is the column (0 = West end, grows eastward), y is the row (0 = North edge, grows
// southward, i.e. down the screen). Absolute directions are degrees, 0 = East, positive = clockwise
// on screen (90 = South). Relative directions are absolute minus facing, in (-180, 180].
#include <cmath>
#include <cstdint>

namespace simplesoccer {

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(Cell, Cell) = default;
};

// A team is named by the half it starts in; it attacks the goal at the other end.
enum class Side : std::uint8_t { West = 0, East = 1 };

constexpr Side opponent(Side s) { return s == Side::West ? Side::East : Side::West; }
constexpr int index(Side s) { return static_cast<int>(s); }
constexpr const char* name(Side s) { return s == Side::West ? "west" : "east"; }

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Maps any angle to (-180, 180]; non-finite input becomes 0 so bad commands cannot poison state.
inline double normalize_degrees(double d) {
  if (!std::isfinite(d)) return 0.0;
  if (d > 180.0 || d <= -180.0) {  // the common in-range case skips the division
    d -= 360.0 * std::floor((d + 180.0) / 360.0);
    if (d <= -180.0) d += 360.0;
  }
  return d;
}

inline double distance(Cell a, Cell b) {
  // Cell offsets are small integers: sqrt of the exact sum of squares, without hypot's cost.
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

// Absolute direction from a to b (degrees, 0 = East, clockwise positive); 0 when a == b.
inline double direction_to(Cell a, Cell b) {
  if (a == b) return 0.0;
  return normalize_degrees(std::atan2(static_cast<double>(b.y - a.y), static_cast<double>(b.x - a.x)) *
                           kRadToDeg);
}

// Rounds half away from zero (std::lround semantics). The sums are positive, where truncation is
// floor: the same result as floor(|v| + 0.5), without the call that floor is below SSE4.1.
inline int round_to_int(double v) {
  return v < 0.0 ? -static_cast<int>(-v + 0.5) : static_cast<int>(v + 0.5);
}

}  // namespace simplesoccer
