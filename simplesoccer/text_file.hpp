// A whole text file read safely: regular files only (a FIFO or a device such as /dev/zero is
// refused before any read could block or run for ever), and at most a bounded size.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace simplesoccer {

inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;  // far above any config or replay

// The text, or the reason it could not be read ("cannot open", "not a regular file", ...).
struct TextFile {
  std::optional<std::string> text;
  std::string problem;
};
TextFile read_text_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace simplesoccer
