#include "robocup/opponents.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace robocup {

namespace fs = std::filesystem;

namespace {

// The library folder helios-base's start.sh puts on LD_LIBRARY_PATH (tools/build-helios writes
// it there), or empty.
std::string library_path(const std::string& folder) {
  std::ifstream in(fs::path(folder) / "start.sh");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("LIBPATH=", 0) == 0) return line.substr(8);
  return {};
}

std::vector<std::string> environment(const std::string& folder) {
  std::string path = library_path(folder);
  if (const char* old = std::getenv("LD_LIBRARY_PATH"); old && *old)
    path += (path.empty() ? "" : ":") + std::string(old);
  return rcss::environment_with("LD_LIBRARY_PATH", path);
}

}  // namespace

std::string helios_folder(const std::string& configured) {
  std::string f = configured;
  if (f.empty())
    if (const char* env = std::getenv("HELIOS")) f = env;
  if (f.empty())
    throw std::runtime_error(
        "no helios-base: set HELIOS or opposition.helios in the experiment to "
        "the folder tools/build-helios prints");
  const fs::path p(f);
  if (!fs::is_directory(p)) throw std::runtime_error("helios-base folder '" + f + "' is not a folder");
  const auto lacks = [&](const std::string& what) {
    return std::runtime_error("helios-base folder '" + f + "' has no " + what +
                              " (tools/build-helios prints the folder it builds)");
  };
  if (!fs::is_regular_file(p / "player.conf")) throw lacks("player.conf");
  if (!fs::is_directory(p / "formations-dt")) throw lacks("formations-dt folder");
  if (::access((p / "sample_player").c_str(), X_OK) != 0) throw lacks("executable sample_player");
  return fs::absolute(p).string();
}

namespace {

std::string log_name(const fs::path& dir, const std::string& team) {
  for (int n = 1;; ++n) {
    const std::string name = "helios-" + team + "-" + std::to_string(n) + ".log";
    if (!fs::exists(dir / name)) return name;
  }
}

std::vector<std::string> arguments(const std::string& folder, const std::string& team, bool goalie,
                                   std::uint16_t port) {
  const fs::path f(folder);
  std::vector<std::string> args{(f / "sample_player").string(),
                                "--player-config",
                                (f / "player.conf").string(),
                                "--config_dir",
                                (f / "formations-dt").string(),
                                "-h",
                                "127.0.0.1",
                                "-p",
                                std::to_string(port),
                                "-t",
                                team};
  if (goalie) args.emplace_back("-g");
  return args;
}

}  // namespace

HeliosPlayer::HeliosPlayer(const std::string& folder, const std::string& team, bool goalie, std::string role,
                           std::uint16_t port, const fs::path& dir)
    : role_(std::move(role)),
      process_(arguments(folder, team, goalie, port), environment(folder), dir, log_name(dir, team)) {}

std::unique_ptr<HeliosPlayer> start_opponent(const evaluation::Opposition& s, int unum, std::uint16_t port,
                                             const fs::path& dir) {
  return std::make_unique<HeliosPlayer>(s.helios, kOpponentTeam, unum == 1,
                                        unum == 1 ? "goalkeeper" : "defender " + std::to_string(unum), port,
                                        dir);
}

std::string HeliosPlayer::name() const {
  return "helios-base's " + role_ + " (pid " + std::to_string(process_.pid()) + ")";
}

std::string HeliosPlayer::log_tail(std::size_t bytes) const {
  const std::string all = process_.log();
  return all.size() > bytes ? "..." + all.substr(all.size() - bytes) : all;
}

}  // namespace robocup
