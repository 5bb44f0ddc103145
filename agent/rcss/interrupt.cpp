#include "rcss/interrupt.hpp"

#include <csignal>

namespace rcss {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_save{false};
extern "C" void on_signal(int) { g_stop = true; }
extern "C" void on_continue(int) { g_save = true; }

}  // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

void catch_interrupts() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void catch_continue() { std::signal(SIGCONT, on_continue); }

bool take_save_request() { return g_save.exchange(false); }

}  // namespace rcss
