// One table of words per enum, indexed by the enum's value, for reading and writing alike:
// `word(e)` writes a setting, `parse(text)` reads it back, `list()` names the choices in errors.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace brain {

template <typename E, std::size_t N>
struct WordTable {
  std::array<std::string_view, N> words;

  constexpr std::string_view word(E e) const { return words[static_cast<std::size_t>(e)]; }

  // Exact match: configuration files spell settings one way.
  constexpr std::optional<E> parse(std::string_view text) const {
    for (std::size_t i = 0; i < N; ++i)
      if (words[i] == text) return static_cast<E>(i);
    return std::nullopt;
  }

  std::string list() const {
    std::string all;
    for (std::string_view w : words) all += (all.empty() ? "" : ", ") + std::string(w);
    return all;
  }
};

}  // namespace brain
