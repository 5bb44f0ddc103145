// Output files that are never seen half-written: a kill leaves the old version or the new one.
#pragma once

#include <filesystem>
#include <string>

namespace run_folder {

// Writes `text` to a temporary file beside `path` (an unpredictable name, created exclusively),
// flushes it to disk, renames it over `path` and syncs the folder, making the folder first if
// need be. A symbolic link at `path` is refused. Throws std::runtime_error naming the path.
void write_atomically(const std::filesystem::path& path, const std::string& text);

// Throws, naming `path`, when write_atomically could not write it (a folder, a link, a folder
// that cannot be made or written); makes its folder and leaves nothing else behind.
void check_writable(const std::filesystem::path& path);

// Throws, naming it, when a file or folder of the run folder `dir` is a symbolic link.
void refuse_links(const std::filesystem::path& dir);

// Removes the temporary files of write_atomically that a killed writer left in the run folder
// `dir` (NAME.tmp.XXXXXX); the caller holds the folder's lock, so no writer is at work.
void remove_unfinished_writes(const std::filesystem::path& dir);

// runs/<name>-<YYYYmmdd>-<HHMMSS>, the default place of a run's output.
std::filesystem::path timestamped_folder(const std::string& name);

}  // namespace run_folder
