#include "rcss/isolation.hpp"

#include <fcntl.h>
#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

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

// The network namespace of the calling thread (not the process's: threads may differ), from
// the kernel's process table.
int thread_namespace() {
  const std::filesystem::path path = std::filesystem::path("/proc") / "thread-self" / "ns" / "net";
  return ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
}

}  // namespace

PrivateNetwork::PrivateNetwork() {
  // A thread of its own makes the namespace, so that no thread of ours has to leave home.
  std::string failure;
  std::thread maker([&] {
    if (::unshare(CLONE_NEWNET) != 0) {
      failure = error_text("unshare(CLONE_NEWNET)");
      return;
    }
    failure = bring_up_loopback();
    if (failure.empty() && (fd_ = thread_namespace()) < 0) failure = error_text("opening the namespace");
  });
  maker.join();
  if (!failure.empty()) {
    if (fd_ >= 0) ::close(fd_);
    throw std::runtime_error("a private network namespace: " + failure);
  }
}

PrivateNetwork::~PrivateNetwork() { ::close(fd_); }

PrivateNetwork::Scope::Scope(const PrivateNetwork* network) {
  if (!network) return;
  home_ = thread_namespace();
  if (home_ < 0) throw std::runtime_error(error_text("network namespace: reading this thread's own"));
  if (::setns(network->fd_, CLONE_NEWNET) != 0) {
    const std::string failure = error_text("network namespace: entering the private one");
    ::close(home_);
    throw std::runtime_error(failure);
  }
}

PrivateNetwork::Scope::~Scope() {
  if (home_ < 0) return;
  // Going home cannot fail where leaving it did not; if it did, this thread's later sockets
  // (MPI's among them) would silently land in the private namespace.
  if (::setns(home_, CLONE_NEWNET) != 0) {
    std::fprintf(stderr, "%s\n", error_text("network namespace: going back").c_str());
    std::abort();
  }
  ::close(home_);
}

IsolationResult isolate_network(Isolation mode) {
  if (mode == Isolation::Off) return {false, "switched off"};
  const IsolationResult r = try_isolate();
  if (!r.isolated && mode == Isolation::Required)
    throw std::runtime_error("network isolation of the training servers is required but unavailable: " +
                             r.detail);
  return r;
}

}  // namespace rcss
