// rcssserver processes of our own (the trainer's pitches, the live tests): each on free loopback ports, with
// its configuration directory (RCSS_CONF_DIR) and working directory in a fresh scratch folder, stopped by its
// PID when the owner goes away.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rcss {

// The lines of a server options file (`server-configs/*.options`): one `name=value` per line,
// `#` comments. Throws std::runtime_error naming `source` and the line of a malformed one.
std::vector<std::string> parse_options(std::string_view text, const std::string& source);

// The server binary to run: `configured` when given, else $RCSSSERVER. Throws with advice on
// how to install rcssserver when neither names an executable file.
std::string server_binary(const std::string& configured);

// The version line the binary prints for --version, e.g. "rcssserver-19.0.0".
std::string server_version(const std::string& binary);

// A base port P with P, P+1 and P+2 free on 127.0.0.1 (player, trainer, online coach).
std::uint16_t free_base_port();

// A child process started in `dir` with stdout and stderr in `dir/log_name`, in a process group
// of its own. stop() and the destructor end the whole group (a wrapper script's children too):
// SIGTERM, then SIGKILL after 0.3 s. Nothing outlives us: a watcher in the group holds the read
// end of a pipe whose only write end is ours, so when this process dies in any way (kill -9,
// OOM) the kernel closes it and the watcher kills the group and removes `scratch` (if given).
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> args, std::vector<std::string> env, const std::filesystem::path& dir,
               const std::string& log_name, const std::filesystem::path& scratch = {});
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  bool running();
  // Waits up to `timeout` for the child to end; its exit code, or nullopt (still running or
  // killed by a signal).
  std::optional<int> wait(std::chrono::milliseconds timeout);
  void stop();
  pid_t pid() const { return started_; }  // as started, also once it has ended (for messages)
  std::string log() const;

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;    // the program's (after the guard's exec), until it is reaped
  pid_t group_ = -1;  // its process group, until stop() has ended it
  pid_t started_ = -1;
  int status_ = 0;
};

// This process's environment with `name` set to `value`.
std::vector<std::string> environment_with(std::string_view name, const std::string& value);

struct ServerSettings {
  std::string binary;                // rcssserver executable
  std::vector<std::string> options;  // server::name=value, as in server-configs/training.options
};

// One rcssserver on base port `port`: the options, then the three ports. It runs in `dir` when
// given (kept afterwards, e.g. for its game logs), else in a scratch folder removed at the end.
class ServerProcess {
 public:
  ServerProcess(const ServerSettings& settings, std::uint16_t port, std::filesystem::path dir = {});
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  ~ServerProcess();

  bool running() { return child_->running(); }
  pid_t pid() const { return child_->pid(); }
  std::uint16_t port() const { return port_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::string log() const { return child_->log(); }
  std::string log_tail(std::size_t bytes = 600) const;

 private:
  std::uint16_t port_;
  bool own_dir_;  // a scratch folder of ours, removed at the end
  std::filesystem::path dir_;
  std::optional<ChildProcess> child_;
};

}  // namespace rcss
