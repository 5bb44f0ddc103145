#include "rcss/isolation.hpp"

#include <fcntl.h>
#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace rcss {
namespace {

std::string error_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool write_file(const char* path, const std::string& text) {
  std::ofstream out(path);
  return static_cast<bool>(out << text << std::flush);
}

// The new namespace's loopback starts down.
std::string bring_up_loopback() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return error_text("socket");
  ifreq request{};
  std::strncpy(request.ifr_name, "lo", IFNAMSIZ - 1);
  std::string failure;
  if (::ioctl(fd, SIOCGIFFLAGS, &request) != 0) {
    failure = error_text("reading the flags of lo");
  } else {
    request.ifr_flags = static_cast<short>(request.ifr_flags | IFF_UP | IFF_RUNNING);
    if (::ioctl(fd, SIOCSIFFLAGS, &request) != 0) failure = error_text("bringing lo up");
  }
  ::close(fd);
  return failure;
}

IsolationResult try_isolate() {
  if (::unshare(CLONE_NEWNET) == 0) {
    const std::string lo = bring_up_loopback();
    if (!lo.empty()) throw std::runtime_error("network isolation: " + lo);  // no way back
    return {true, "a network namespace of its own (loopback only)"};
  }
  const std::string as_root = error_text("unshare(CLONE_NEWNET)");
  const uid_t uid = ::getuid();
  const gid_t gid = ::getgid();
  if (::unshare(CLONE_NEWUSER | CLONE_NEWNET) != 0)
    return {false, as_root + "; " + error_text("unshare(CLONE_NEWUSER | CLONE_NEWNET)")};
  // Past this point the process has left its namespaces: a failure cannot be undone.
  if (!write_file("/proc/self/setgroups", "deny") ||
      !write_file("/proc/self/uid_map", std::to_string(uid) + " " + std::to_string(uid) + " 1") ||
      !write_file("/proc/self/gid_map", std::to_string(gid) + " " + std::to_string(gid) + " 1"))
    throw std::runtime_error("network isolation: cannot map the user into the new user namespace");
  const std::string lo = bring_up_loopback();
  if (!lo.empty()) throw std::runtime_error("network isolation: " + lo);
  return {true, "a user and network namespace of its own (loopback only)"};
}

}  // namespace

IsolationResult isolate_network(Isolation mode) {
  if (mode == Isolation::Off) return {false, "switched off"};
  const IsolationResult r = try_isolate();
  if (!r.isolated && mode == Isolation::Required)
    throw std::runtime_error("network isolation of the training servers is required but unavailable: " +
                             r.detail);
  return r;
}

}  // namespace rcss
