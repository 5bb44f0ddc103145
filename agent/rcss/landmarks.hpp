// The fixed objects of the rcssserver 19 pitch (landmarks.md of the server captures:
// LandmarkReader::loadDefaults): 53 flags, 2 goals and 4 lines, in server coordinates
// (x towards the right goal, y towards the bottom touch line, angles clockwise).
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace rcss {

struct Landmark {
  std::string_view name;  // short name without parentheses: "f c t", "g r"
  double x, y;
};

enum class Line : int { Left, Right, Top, Bottom };  // x = -52.5, x = 52.5, y = -34, y = 34

struct LineGeometry {
  std::string_view name;  // "l l", "l r", "l t", "l b"
  bool vertical;          // x = coordinate (left/right) or y = coordinate (top/bottom)
  double coordinate;
  double normal_deg;  // outward normal, server angle convention
};

inline constexpr double kPitchHalfLength = 52.5;
inline constexpr double kGoalHalfWidth = 7.01;  // rcssserver's goal_width 14.02, halved
inline constexpr double kPitchHalfWidth = 34.0;

std::span<const Landmark> landmarks();  // in the server's see order
const LineGeometry& line_geometry(Line line);

// Look-up by the words of a see object's name, e.g. {"f", "c", "t"}; long names ("flag",
// "goal", "line") are accepted too. Returns the index into landmarks().
std::optional<int> find_landmark(std::span<const std::string_view> words);
std::optional<Line> find_line(std::string_view side);  // "l", "r", "t", "b"

}  // namespace rcss
