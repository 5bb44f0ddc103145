#include "rcss/landmarks.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace rcss {
namespace {

constexpr std::array<Landmark, 55> kLandmarks{{
    {"f c", 0, 0},          {"f c t", 0, -34},       {"f c b", 0, 34},
    {"f r t", 52.5, -34},   {"f r b", 52.5, 34},     {"f l t", -52.5, -34},
    {"f l b", -52.5, 34},   {"f g r b", 52.5, 7.01}, {"g r", 52.5, 0},
    {"f g r t", 52.5, -7.01}, {"f g l b", -52.5, 7.01}, {"g l", -52.5, 0},
    {"f g l t", -52.5, -7.01}, {"f p r b", 36, 20.16}, {"f p r c", 36, 0},
    {"f p r t", 36, -20.16}, {"f p l b", -36, 20.16}, {"f p l c", -36, 0},
    {"f p l t", -36, -20.16}, {"f t 0", 0, -39},      {"f t r 10", 10, -39},
    {"f t r 20", 20, -39},  {"f t r 30", 30, -39},   {"f t r 40", 40, -39},
    {"f t r 50", 50, -39},  {"f t l 10", -10, -39},  {"f t l 20", -20, -39},
    {"f t l 30", -30, -39}, {"f t l 40", -40, -39},  {"f t l 50", -50, -39},
    {"f b 0", 0, 39},       {"f b r 10", 10, 39},    {"f b r 20", 20, 39},
    {"f b r 30", 30, 39},   {"f b r 40", 40, 39},    {"f b r 50", 50, 39},
    {"f b l 10", -10, 39},  {"f b l 20", -20, 39},   {"f b l 30", -30, 39},
    {"f b l 40", -40, 39},  {"f b l 50", -50, 39},   {"f r 0", 57.5, 0},
    {"f r t 10", 57.5, -10}, {"f r t 20", 57.5, -20}, {"f r t 30", 57.5, -30},
    {"f r b 10", 57.5, 10}, {"f r b 20", 57.5, 20},  {"f r b 30", 57.5, 30},
    {"f l 0", -57.5, 0},    {"f l t 10", -57.5, -10}, {"f l t 20", -57.5, -20},
    {"f l t 30", -57.5, -30}, {"f l b 10", -57.5, 10}, {"f l b 20", -57.5, 20},
    {"f l b 30", -57.5, 30},
}};

constexpr std::array<LineGeometry, 4> kLines{{
    {"l l", true, -52.5, 180}, {"l r", true, 52.5, 0}, {"l t", false, -34, -90}, {"l b", false, 34, 90},
}};

struct Key {
  std::string_view name;
  int index;
};

// Sorted names for binary search, built once.
const std::array<Key, 55>& sorted_keys() {
  static const std::array<Key, 55> keys = [] {
    std::array<Key, 55> k{};
    for (std::size_t i = 0; i < kLandmarks.size(); ++i) k[i] = {kLandmarks[i].name, static_cast<int>(i)};
    std::sort(k.begin(), k.end(), [](const Key& a, const Key& b) { return a.name < b.name; });
    return k;
  }();
  return keys;
}

std::string_view short_word(std::string_view w) {
  if (w == "flag") return "f";
  if (w == "goal") return "g";
  return w;
}

}  // namespace

std::span<const Landmark> landmarks() { return kLandmarks; }
const LineGeometry& line_geometry(Line line) { return kLines[static_cast<std::size_t>(line)]; }

std::optional<int> find_landmark(std::span<const std::string_view> words) {
  std::array<char, 24> buf{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string_view w = i == 0 ? short_word(words[i]) : words[i];
    if (n + w.size() + 1 > buf.size()) return std::nullopt;
    if (i > 0) buf[n++] = ' ';
    std::copy(w.begin(), w.end(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    n += w.size();
  }
  const std::string_view key(buf.data(), n);
  const auto& keys = sorted_keys();
  const auto it = std::lower_bound(keys.begin(), keys.end(), key,
                                   [](const Key& k, std::string_view s) { return k.name < s; });
  if (it == keys.end() || it->name != key) return std::nullopt;
  return it->index;
}

std::optional<Line> find_line(std::string_view side) {
  if (side == "l") return Line::Left;
  if (side == "r") return Line::Right;
  if (side == "t") return Line::Top;
  if (side == "b") return Line::Bottom;
  return std::nullopt;
}

}  // namespace rcss
