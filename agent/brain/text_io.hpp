// Text in and out for every part above the simulator: whole files read in one go, and numbers
// written with one formatter.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace brain {

// The whole file, bytes as they are. Throws std::runtime_error "PATH: cannot open WHAT", "PATH:
// WHAT is not a regular file" (/dev/zero, a pipe) or "PATH: WHAT larger than N bytes".
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;
std::string read_text_file(const std::filesystem::path& path, std::string_view what = "file",
                           std::size_t max_bytes = kMaxTextFileBytes);

// `text` made safe to show on a terminal or in a log: control bytes as \xNN, and at most
// `max_bytes` of it, then how much was left out.
std::string printable(std::string_view text, std::size_t max_bytes = 200);

// A name that can be one folder or file name anywhere: 1-100 of letters, digits, '.', '_', '-',
// not starting with '.', so it never climbs out of (or hides in) the folder it is put in.
bool is_plain_name(std::string_view name);
inline constexpr std::string_view kPlainNameRule =
    "must be 1-100 letters, digits, '.', '_' or '-', not first '.', as it names a folder";

// printf-style: `digits` significant digits (%g; 17 round-trips a double), or with `fixed`
// `digits` digits after the point (%f).
enum class Notation { General, Fixed };
std::string format_number(double value, int digits = 17, Notation notation = Notation::General);

}  // namespace brain
