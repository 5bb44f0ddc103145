#include "rcss/landmarks.hpp"

#include <array>
#include <cstdint>

namespace rcss {
namespace {

constexpr std::array<Landmark, 55> kLandmarks{{
    {"f c", 0, 0},
    {"f c t", 0, -34},
    {"f c b", 0, 34},
    {"f r t", 52.5, -34},
    {"f r b", 52.5, 34},
    {"f l t", -52.5, -34},
    {"f l b", -52.5, 34},
    {"f g r b", 52.5, 7.01},
    {"g r", 52.5, 0},
    {"f g r t", 52.5, -7.01},
    {"f g l b", -52.5, 7.01},
    {"g l", -52.5, 0},
    {"f g l t", -52.5, -7.01},
    {"f p r b", 36, 20.16},
    {"f p r c", 36, 0},
    {"f p r t", 36, -20.16},
    {"f p l b", -36, 20.16},
    {"f p l c", -36, 0},
    {"f p l t", -36, -20.16},
    {"f t 0", 0, -39},
    {"f t r 10", 10, -39},
    {"f t r 20", 20, -39},
    {"f t r 30", 30, -39},
    {"f t r 40", 40, -39},
    {"f t r 50", 50, -39},
    {"f t l 10", -10, -39},
    {"f t l 20", -20, -39},
    {"f t l 30", -30, -39},
    {"f t l 40", -40, -39},
    {"f t l 50", -50, -39},
    {"f b 0", 0, 39},
    {"f b r 10", 10, 39},
    {"f b r 20", 20, 39},
    {"f b r 30", 30, 39},
    {"f b r 40", 40, 39},
    {"f b r 50", 50, 39},
    {"f b l 10", -10, 39},
    {"f b l 20", -20, 39},
    {"f b l 30", -30, 39},
    {"f b l 40", -40, 39},
    {"f b l 50", -50, 39},
    {"f r 0", 57.5, 0},
    {"f r t 10", 57.5, -10},
    {"f r t 20", 57.5, -20},
    {"f r t 30", 57.5, -30},
    {"f r b 10", 57.5, 10},
    {"f r b 20", 57.5, 20},
    {"f r b 30", 57.5, 30},
    {"f l 0", -57.5, 0},
    {"f l t 10", -57.5, -10},
    {"f l t 20", -57.5, -20},
    {"f l t 30", -57.5, -30},
    {"f l b 10", -57.5, 10},
    {"f l b 20", -57.5, 20},
    {"f l b 30", -57.5, 30},
}};

constexpr std::array<LineGeometry, 4> kLines{{
    {"l l", true, -52.5, 180},
    {"l r", true, 52.5, 0},
    {"l t", false, -34, -90},
    {"l b", false, 34, 90},
}};

// Every short name has at most 8 characters ("f t r 50"), so a name packed into 64 bits is
// its key; look-ups compare integers, not strings.
constexpr std::size_t kMaxName = 8;

constexpr std::uint64_t pack(std::string_view name) {
  std::uint64_t k = 0;
  for (const char c : name) k = (k << 8) | static_cast<unsigned char>(c);
  return k;
}

constexpr std::array<std::uint64_t, 55> kKeys = [] {
  std::array<std::uint64_t, 55> k{};
  for (std::size_t i = 0; i < kLandmarks.size(); ++i) k[i] = pack(kLandmarks[i].name);
  return k;
}();

std::string_view short_word(std::string_view w) {
  if (w == "flag") return "f";
  if (w == "goal") return "g";
  return w;
}

}  // namespace

std::span<const Landmark> landmarks() { return kLandmarks; }
const LineGeometry& line_geometry(Line line) { return kLines[static_cast<std::size_t>(line)]; }

std::optional<int> find_landmark(std::span<const std::string_view> words) {
  std::uint64_t key = 0;  // the words joined by spaces, packed as pack() does
  std::size_t n = 0;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string_view w = i == 0 ? short_word(words[i]) : words[i];
    if (n + w.size() + (i > 0 ? 1 : 0) > kMaxName) return std::nullopt;  // longer than any name
    if (i > 0) key = (key << 8) | static_cast<unsigned char>(' ');
    for (const char c : w) key = (key << 8) | static_cast<unsigned char>(c);
    n += w.size() + (i > 0 ? 1 : 0);
  }
  // Names start with 'f' or 'g'; leading NULs would pack like nothing.
  if (n == 0 || words[0].empty() || words[0][0] == '\0') return std::nullopt;
  for (std::size_t i = 0; i < kKeys.size(); ++i)
    if (kKeys[i] == key) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<Line> find_line(std::string_view side) {
  if (side == "l") return Line::Left;
  if (side == "r") return Line::Right;
  if (side == "t") return Line::Top;
  if (side == "b") return Line::Bottom;
  return std::nullopt;
}

}  // namespace rcss
