#include "rcss/server.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/ip/udp.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rcss {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::vector<std::string> parse_options(std::string_view text, const std::string& source) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    std::string option = line.substr(b, e - b + 1);
    const auto eq = option.find('=');
    if (eq == std::string::npos || eq == 0 || option.find("::") == std::string::npos ||
        option.find_first_of(" \t") != std::string::npos)
      throw std::runtime_error(source + ":" + std::to_string(n) +
                               ": expected one option as server::name=value, got '" + option + "'");
    out.push_back(std::move(option));
  }
  return out;
}

std::string server_binary(const std::string& configured) {
  std::string b = configured;
  if (b.empty())
    if (const char* env = std::getenv("RCSSSERVER")) b = env;
  if (b.empty())
    throw std::runtime_error(
        "no rcssserver binary: set RCSSSERVER or robocup.server in the experiment "
        "(install rcssserver 17 or newer from github.com/rcsoccersim/rcssserver, or build a release "
        "with tools/build-rcssserver SOURCE.tar.gz)");
  if (::access(b.c_str(), X_OK) != 0 || fs::is_directory(b))
    throw std::runtime_error("rcssserver binary '" + b + "' is not an executable file");
  return fs::absolute(b).string();  // the server starts in its own folder: a relative path would break
}

namespace {

constexpr const char* kScratchPrefix = "fs-rcss-";

// Scratch folders of processes that are gone (killed before they could clean up), removed once
// per process; each folder names its owner in a file `owner`.
void remove_stale_scratch_dirs() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::temp_directory_path(), ec)) {
      if (entry.path().filename().string().rfind(kScratchPrefix, 0) != 0) continue;
      std::ifstream owner(entry.path() / "owner");
      long pid = 0;
      if (owner >> pid && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        fs::remove_all(entry.path(), ec);
    }
  });
}

fs::path scratch_dir() {
  remove_stale_scratch_dirs();
  std::string tmpl = (fs::temp_directory_path() / (std::string(kScratchPrefix) + "XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a scratch folder for rcssserver");
  std::ofstream(fs::path(tmpl) / "owner") << ::getpid() << "\n";
  return tmpl;
}

// The read end of the lifeline: a pipe whose write end only this process holds (close-on-exec,
// so no child inherits it). Its descriptors sit above 10, clear of the 3 the guard reads. A
// process forked from ours (without exec) makes its own, and lets go of the one it inherited.
int lifeline() {
  static std::mutex mutex;
  static pid_t owner = -1;
  static int read_end = -1, write_end = -1;
  const std::lock_guard lock(mutex);
  if (owner == ::getpid()) return read_end;
  if (owner > 0) {
    ::close(read_end);
    ::close(write_end);
  }
  owner = read_end = write_end = -1;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  read_end = ::fcntl(fds[0], F_DUPFD_CLOEXEC, 10);
  write_end = ::fcntl(fds[1], F_DUPFD_CLOEXEC, 10);
  ::close(fds[0]);
  ::close(fds[1]);
  if (read_end < 0 || write_end < 0) throw std::runtime_error("cannot place the lifeline pipe");
  owner = ::getpid();
  return read_end;  // the write end stays open, unused, until this process ends
}

// Runs the program ("$@") in this process group, with a watcher beside it: when the lifeline
// (descriptor 3) reaches end of file, our process is gone, and the watcher leaves the group
// (setsid), kills the whole group and removes the scratch folder ($1, if not empty).
constexpr const char* kGuard =
    "scratch=$1; shift\n"
    "{ cat <&3 >/dev/null 2>&1\n"
    "  exec setsid sh -c 'kill -KILL -\"$1\" 2>/dev/null; sleep 0.2; [ -z \"$2\" ] || rm -rf -- \"$2\"' "
    "guard $$ \"$scratch\"\n"
    "} </dev/null &\n"
    "exec 3<&-\n"
    "exec \"$@\"\n";

}  // namespace

std::string server_version(const std::string& binary) {
  const fs::path tmpl = scratch_dir();
  std::string version = "unknown";
  {
    ChildProcess child({binary, "--version"}, environment_with("RCSS_CONF_DIR", tmpl.string()), tmpl,
                       "version.txt", tmpl);
    child.wait(3000ms);
    std::istringstream in(child.log());
    for (std::string line; std::getline(in, line);)
      if (line.rfind("rcssserver", 0) == 0) {
        version = line.substr(0, line.find_first_of(" \r\n"));
        break;
      }
  }
  std::error_code ec;
  fs::remove_all(tmpl, ec);
  return version;
}

std::uint16_t free_base_port() {
  namespace asio = boost::asio;
  using asio::ip::udp;
  asio::io_context io;
  const auto loopback = asio::ip::make_address("127.0.0.1");
  for (int attempt = 0; attempt < 50; ++attempt) {
    udp::socket first(io, udp::endpoint(loopback, 0));
    const std::uint16_t p = first.local_endpoint().port();
    if (p > 65533) continue;
    boost::system::error_code e1, e2;
    udp::socket second(io), third(io);
    second.open(udp::v4());
    third.open(udp::v4());
    second.bind(udp::endpoint(loopback, static_cast<std::uint16_t>(p + 1)), e1);
    third.bind(udp::endpoint(loopback, static_cast<std::uint16_t>(p + 2)), e2);
    if (!e1 && !e2) return p;
  }
  throw std::runtime_error("no three consecutive free UDP ports on 127.0.0.1");
}

std::vector<std::string> environment_with(std::string_view name, const std::string& value) {
  std::vector<std::string> env;
  const std::string prefix = std::string(name) + "=";
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).rfind(prefix, 0) != 0) env.emplace_back(*e);
  env.push_back(prefix + value);
  return env;
}

ChildProcess::ChildProcess(std::vector<std::string> args, std::vector<std::string> env, const fs::path& dir,
                           const std::string& log_name, const fs::path& scratch)
    : log_(dir / log_name) {
  const std::string program = args.at(0);
  if (::access(program.c_str(), X_OK) != 0)
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(errno));
  args.insert(args.begin(), {"/bin/sh", "-c", kGuard, "fs-guard", scratch.string()});
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string log = log_.string();
  posix_spawn_file_actions_t actions;
  const int lifeline_fd = lifeline();  // may throw: before anything needs releasing
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_adddup2(&actions, lifeline_fd, 3);
  // Nothing else of ours reaches the child: sockets (Asio's are not close-on-exec), the other
  // servers' probe ports, temporary files.
  posix_spawn_file_actions_addclosefrom_np(&actions, 4);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setpgroup(&attributes, 0);  // a group of its own, led by the program
  posix_spawnattr_setflags(&attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = ::posix_spawn(&pid_, "/bin/sh", &actions, &attributes, argv.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(rc));
  }
  group_ = started_ = pid_;
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    pid_ = -1;
    status_ = status;
  } else if (r < 0 && errno == ECHILD) {  // reaped elsewhere (SIGCHLD ignored): it has ended
    pid_ = -1;
    status_ = 0;
  }
  return pid_ > 0;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (running() && Clock::now() < deadline) std::this_thread::sleep_for(2ms);
  if (running() || !WIFEXITED(status_)) return std::nullopt;
  return WEXITSTATUS(status_);
}

void ChildProcess::stop() {
  if (group_ <= 0) return;
  if (running()) {
    ::kill(-group_, SIGTERM);
    wait(300ms);  // a synch-mode server may wait out a cycle first
  }
  ::kill(-group_, SIGKILL);  // whatever is left: the watcher, a wrapper's children
  if (pid_ > 0) ::waitpid(pid_, &status_, 0);
  pid_ = -1;
  group_ = -1;
}

std::string ChildProcess::log() const {
  std::ifstream in(log_);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ServerProcess::ServerProcess(const ServerSettings& settings, std::uint16_t port, fs::path dir)
    : port_(port), own_dir_(dir.empty()), dir_(own_dir_ ? scratch_dir() : std::move(dir)) {
  fs::create_directories(dir_);
  std::vector<std::string> args{settings.binary};
  args.insert(args.end(), settings.options.begin(), settings.options.end());
  args.push_back("server::port=" + std::to_string(port));
  args.push_back("server::coach_port=" + std::to_string(port + 1));
  args.push_back("server::olcoach_port=" + std::to_string(port + 2));
  try {
    child_.emplace(std::move(args), environment_with("RCSS_CONF_DIR", dir_.string()), dir_, "server.log",
                   own_dir_ ? dir_ : fs::path());
  } catch (...) {
    std::error_code ec;
    if (own_dir_) fs::remove_all(dir_, ec);
    throw;
  }
}

ServerProcess::~ServerProcess() {
  child_.reset();  // stops the server
  std::error_code ec;
  if (own_dir_) fs::remove_all(dir_, ec);
}

std::string ServerProcess::log_tail(std::size_t bytes) const {
  const std::string all = log();
  return all.size() > bytes ? "..." + all.substr(all.size() - bytes) : all;
}

}  // namespace rcss
