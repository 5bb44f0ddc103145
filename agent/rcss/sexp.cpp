#include "rcss/sexp.hpp"

#include <algorithm>
#include <array>
#include <charconv>

namespace rcss {
namespace {

// Character classes by table: the reader looks at every byte of every message.
constexpr std::uint8_t kSpace = 1, kDelimiter = 2;
constexpr std::array<std::uint8_t, 256> kClass = [] {
  std::array<std::uint8_t, 256> t{};
  for (const unsigned char c : {' ', '\t', '\n', '\r', '\0'}) t[c] = kSpace | kDelimiter;
  for (const unsigned char c : {'(', ')', '"'}) t[c] = kDelimiter;
  return t;
}();
bool is_space(char c) { return kClass[static_cast<unsigned char>(c)] & kSpace; }
bool is_delimiter(char c) { return kClass[static_cast<unsigned char>(c)] & kDelimiter; }

// Plain decimals ("-0.352", "62.8") as integer / 10^k: both exact, so the quotient is the
// correctly rounded value, as from_chars gives, at a fraction of its cost. Others: nullopt.
std::optional<double> plain_decimal(std::string_view t) {
  static constexpr std::array<double, 16> kPow10{1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = 0;
  const bool negative = !t.empty() && t[0] == '-';
  if (negative) ++i;
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = -1;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '.' && decimals < 0) {
      decimals = 0;
      continue;
    }
    if (c < '0' || c > '9' || digits == 15) return std::nullopt;
    mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
    ++digits;
    if (decimals >= 0) ++decimals;
  }
  if (digits == 0) return std::nullopt;
  const double v = static_cast<double>(mantissa) / kPow10[static_cast<std::size_t>(std::max(decimals, 0))];
  return negative ? -v : v;
}

}  // namespace

int Node::size() const {
  int k = 0;
  for (Node n = first(); n.valid(); n = n.next()) ++k;
  return k;
}

std::optional<double> Node::number() const {
  if (!is_atom()) return std::nullopt;
  const std::string_view t = text();
  if (const auto fast = plain_decimal(t)) return fast;
  const char* b = t.data();
  if (!t.empty() && *b == '+') ++b;  // from_chars rejects a leading '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<int> Node::integer() const {
  if (!is_atom()) return std::nullopt;
  const std::string_view t = text();
  int v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size()) return std::nullopt;
  return v;
}

inline std::uint32_t Sexp::add(Node::Kind kind, std::string_view text, std::uint32_t parent) {
  const auto i = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({kind, 0, 0, 0, text});
  Entry& p = nodes_[parent];
  if (p.last)
    nodes_[p.last].next = i;
  else
    p.first = i;
  p.last = i;
  return i;
}

bool Sexp::parse(std::string_view text) {
  nodes_.clear();
  nodes_.push_back({Node::Kind::List, 0, 0, 0, {}});
  error_ = {};
  if (text.size() > kMaxText) return fail("message too long");
  std::array<std::uint32_t, kMaxDepth + 1> stack{};
  int depth = 0;  // stack[depth] is the open list; stack[0] the root
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (is_space(c)) {
      ++i;
    } else if (c == '(') {
      if (depth == kMaxDepth) return fail("nested too deeply");
      const std::uint32_t n = add(Node::Kind::List, {}, stack[static_cast<std::size_t>(depth)]);
      stack[static_cast<std::size_t>(++depth)] = n;
      ++i;
    } else if (c == ')') {
      if (depth == 0) return fail("unbalanced ')'");
      --depth;
      ++i;
    } else if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) return fail("unterminated string");
      add(Node::Kind::String, text.substr(i + 1, close - i - 1), stack[static_cast<std::size_t>(depth)]);
      i = close + 1;
    } else {
      std::size_t j = i;
      while (j < text.size() && !is_delimiter(text[j])) ++j;
      add(Node::Kind::Atom, text.substr(i, j - i), stack[static_cast<std::size_t>(depth)]);
      i = j;
    }
  }
  if (depth != 0) return fail("missing ')'");
  if (!nodes_[0].first) return fail("empty message");
  return true;
}

}  // namespace rcss
