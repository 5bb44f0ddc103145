// A named FIFO in a scratch folder, for the readers that must refuse one instead of blocking on
// it, and a way to run such a read with a deadline (a reader that blocks fails the test; one
// that a writer opening and closing the FIFO does not release ends the test binary).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <string>

namespace test_support {

inline std::filesystem::path make_fifo(const std::filesystem::path& dir) {
  const std::filesystem::path p = dir / "fifo";
  ::mkfifo(p.c_str(), 0600);
  return p;
}

// The error `read` throws, "" when it returns, or "blocked" when it has not ended within 5 s.
inline std::string error_without_blocking(const std::filesystem::path& fifo, std::function<void()> read) {
  auto done = std::async(std::launch::async, [read] {
    try {
      read();
      return std::string();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  });
  if (done.wait_for(std::chrono::seconds(5)) == std::future_status::ready) return done.get();
  const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // EOF for a reader blocked in open
  if (w >= 0) ::close(w);
  if (done.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    std::fprintf(stderr, "a read of %s still runs: the reader blocks or reads for ever\n", fifo.c_str());
    std::_Exit(1);  // the stuck thread cannot be joined
  }
  return "blocked";
}

}  // namespace test_support
