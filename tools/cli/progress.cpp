#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace cli {

Progress::Progress(std::string what, std::int64_t total)
    : what_(std::move(what)),
      total_(total),
      tty_(on_terminal()),
      start_(std::chrono::steady_clock::now()),
      drawn_(start_) {
  draw(true);
}

Progress::~Progress() { clear(); }

void Progress::advance(std::int64_t n, const std::string& detail) {
  const std::lock_guard lock(mutex_);
  done_ += n;
  if (!detail.empty()) detail_ = detail;
  draw(done_ >= total_);
}

void Progress::clear() {
  if (tty_) std::fprintf(stderr, "\r%-110s\r", "");
}

bool Progress::on_terminal() { return ::isatty(STDERR_FILENO) != 0; }

std::string Progress::clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

void Progress::draw(bool force) {
  if (!tty_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - drawn_ < std::chrono::milliseconds(200)) return;  // a terminal needs no more
  drawn_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done_) / seconds : 0;
  const std::string eta = done_ > 0 ? clock(static_cast<double>(total_ - done_) / rate) : "?";
  std::fprintf(stderr, "\r%-110.110s",
               (what_ + " " + std::to_string(done_) + "/" + std::to_string(total_) +
                (detail_.empty() ? "" : "  " + detail_) + "  ETA " + eta)
                   .c_str());
  std::fflush(stderr);
}

}  // namespace cli
