// The command-line convention every binary shares: --version, usage errors that exit 2 naming the
// option, one log line format on standard error, and where installed data is found.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace cli {

// Exit statuses, the same for every command (README "Exit codes").
inline constexpr int kSuccess = 0, kFailure = 1, kUsage = 2, kInterrupted = 130;

// "trainer 1.0.0 (git 0123456789ab)": the version and the commit the binary was built from.
std::string version_line(std::string_view program);

// --version on the app, printing version_line.
void add_version(CLI::App& app, std::string_view program);

// Parses the command line. Empty: go on. Otherwise the status to exit with: 0 after --help or
// --version, kUsage after a usage error, which is printed as "PROGRAM: error: MESSAGE".
std::optional<int> parse(CLI::App& app, std::string_view program, int argc, char** argv);

// A usage error found after parsing: printed like CLI11's, returns kUsage.
int usage_error(std::string_view program, const std::string& message);

// Every warning and note as one line "PROGRAM: LEVEL: message" on standard error. LEVEL is one
// of trace | debug | info | warn | error | off.
void set_up_logging(std::string_view program, const std::string& level);
inline constexpr const char* kLogLevels = "trace | debug | info | warn | error | off";
CLI::Validator log_level();

// A relative data path that does not exist from the current folder is looked up in
// $FUZZY_SOCCER_DATA, then in the installed share/fuzzy-soccer beside this binary's bin/; the
// path is returned unchanged when none has it (so the caller's error names it as given).
std::string find_data(const std::string& path);

// --seed's check: an unsigned 64-bit number (strtoull alone would wrap "-1" around).
CLI::Validator seed();

// CLI11 transforms: find_data, then require a regular file or a folder.
CLI::Validator data_file();
CLI::Validator data_file_or_folder();

// The installed data folder of this binary (bin/../share/fuzzy-soccer), whether or not it exists.
std::string installed_data_dir();

}  // namespace cli
