// A long command's progress on a terminal: one line rewritten in place with what is done, the
// rate and an ETA. Silent when standard error is not a terminal (logs stay clean).
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace cli {

class Progress {
 public:
  // `what` names the work ("walk points", "games"), `total` its size.
  Progress(std::string what, std::int64_t total);
  ~Progress();  // clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `n` more done (any thread); `detail` replaces the text after the count when not empty.
  void advance(std::int64_t n = 1, const std::string& detail = {});
  void clear();  // before printing a line of one's own

  static bool on_terminal();  // standard error is a terminal

  // h:mm:ss
  static std::string clock(double seconds);

 private:
  void draw(bool force);
  std::string what_, detail_;
  std::int64_t total_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_, drawn_;
  std::mutex mutex_;
};

}  // namespace cli
