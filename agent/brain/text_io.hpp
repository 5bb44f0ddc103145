// Text in and out for every part above the simulator: whole files read in one go, and numbers
// written with one formatter.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace brain {

// The whole file, bytes as they are. Throws std::runtime_error "PATH: cannot open WHAT", or
// "PATH: WHAT larger than N bytes" (so /dev/zero or a runaway file cannot eat the memory).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;
std::string read_text_file(const std::filesystem::path& path, std::string_view what = "file",
                           std::size_t max_bytes = kMaxTextFileBytes);

// printf-style: `digits` significant digits (%g; 17 round-trips a double), or with `fixed`
// `digits` digits after the point (%f).
enum class Notation { General, Fixed };
std::string format_number(double value, int digits = 17, Notation notation = Notation::General);

}  // namespace brain
