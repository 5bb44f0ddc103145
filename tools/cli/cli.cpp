#include "cli/cli.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/release_info.hpp"

namespace fsys = std::filesystem;

namespace cli {

namespace {
// Control characters written as \xNN: what a server, a file or a team name puts in a message
// can neither break its line nor drive the terminal.
template <typename Out>
void escape(std::string_view text, Out& out) {
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out.append(buf, buf + 4);
    } else {
      out.push_back(c);
    }
  }
}

class EscapedMessage : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    escape(std::string_view(msg.payload.data(), msg.payload.size()), dest);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<EscapedMessage>(); }
};
}  // namespace

std::string version_line(std::string_view program) {
  return std::string(program) + " " + std::string(release::kVersion) + " (git " +
         std::string(release::commit()) + ")";
}

void add_version(CLI::App& app, std::string_view program) {
  app.set_version_flag("--version", version_line(program), "print the version and the git commit, and exit");
}

std::optional<int> parse(CLI::App& app, std::string_view program, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(program, e.what());
  }
}

int usage_error(std::string_view program, const std::string& message) {
  std::string escaped;
  escape(message, escaped);
  std::cerr << program << ": error: " << escaped << "\n" << program << ": run with --help for usage\n";
  return kUsage;
}

void set_up_logging(std::string_view program, const std::string& level) {
  auto logger = spdlog::get(std::string(program));
  if (!logger) logger = spdlog::stderr_color_mt(std::string(program));
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<EscapedMessage>('*').set_pattern("%n: %^%l%$: %*");
  logger->set_formatter(std::move(formatter));
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(level));
}

CLI::Validator log_level() {
  return CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}).description(kLogLevels);
}

std::string installed_data_dir() {
  std::error_code ec;
  const fsys::path exe = fsys::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path() / release::kBinToData).lexically_normal().string();
}

std::string find_data(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fsys::path(path).is_absolute() || fsys::exists(path, ec)) return path;
  const char* env = std::getenv("FUZZY_SOCCER_DATA");
  for (const std::string& root : {std::string(env ? env : ""), installed_data_dir()}) {
    if (root.empty()) continue;
    const fsys::path candidate = fsys::path(root) / path;
    if (fsys::exists(candidate, ec)) return candidate.string();
  }
  return path;
}

CLI::Validator seed() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::uint64_t n = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
        if (ec != std::errc{} || end != value.data() + value.size() || value.empty())
          return "a seed is a whole number from 0 to 18446744073709551615, not '" + value + "'";
        return {};
      },
      "UINT64");
}

namespace {
CLI::Validator found(const char* kind, bool folders) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        value = find_data(value);
        std::error_code ec;
        const auto status = fsys::status(value, ec);
        if (fsys::is_regular_file(status) || (folders && fsys::is_directory(status))) return {};
        if (!fsys::exists(status)) return std::string("no such ") + kind + ": " + value;
        return std::string(folders ? "neither a file nor a folder: " : "not a regular file: ") + value;
      },
      folders ? "FILE|FOLDER" : "FILE");
}
}  // namespace

CLI::Validator data_file() { return found("file", false); }
CLI::Validator data_file_or_folder() { return found("file or folder", true); }

}  // namespace cli
