#include "rcss/interrupt.hpp"

#include <csignal>

namespace rcss {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

}  // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

void catch_interrupts() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace rcss
