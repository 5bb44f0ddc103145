// Processes as /proc shows them, for the tests that check nothing outlives its owner.
#pragma once

#include <sys/types.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace test_support {

// The kernel's process table, and the folder of `pid` in it (of this process for 0 or less).
inline const std::filesystem::path kProc{"/proc"};
inline std::filesystem::path proc_dir(pid_t pid = 0) {
  return kProc / (pid > 0 ? std::to_string(pid) : std::string("self"));
}

// A file of /proc, whole; empty when its process ended meanwhile (libstdc++ throws when a read
// of a vanished process's file fails, whatever the stream's exception mask).
inline std::string proc_text(const std::filesystem::path& file) {
  try {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  } catch (const std::ios_base::failure&) {
    return {};
  }
}

// Gone: /proc no longer lists it, or it is a zombie nobody reaped yet.
inline bool gone(pid_t pid) {
  std::ifstream stat(proc_dir(pid) / "stat");
  std::string p, comm, state;
  return !(stat >> p >> comm >> state) || state == "Z";
}

inline bool gone_within(pid_t pid, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!gone(pid) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return gone(pid);
}

// The processes whose environment holds `marker` (FS_TEST_MARK=...), ours excluded.
inline std::vector<pid_t> marked_processes(const std::string& marker) {
  std::vector<pid_t> found;
  for (const auto& entry : std::filesystem::directory_iterator(kProc)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos || std::stoi(name) == ::getpid()) continue;
    const std::string env = proc_text(entry.path() / "environ");
    if (env.find(marker) != std::string::npos && !gone(std::stoi(name))) found.push_back(std::stoi(name));
  }
  return found;
}

}  // namespace test_support
