// Output files that are never seen half-written: a kill leaves the old version or the new one.
#pragma once

#include <filesystem>
#include <string>

namespace run_folder {

// Writes `text` to a temporary file beside `path`, flushes it to disk and renames it over
// `path`, making its folder first if need be. Throws std::runtime_error naming the path on failure.
void write_atomically(const std::filesystem::path& path, const std::string& text);

// runs/<name>-<YYYYmmdd>-<HHMMSS>, the default place of a run's output.
std::filesystem::path timestamped_folder(const std::string& name);

}  // namespace run_folder
