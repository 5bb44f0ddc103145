// Ctrl-C for runs that own server processes: SIGINT and SIGTERM raise a flag that the
// evaluators poll, so servers are stopped and the last checkpoint stays the resume point.
#pragma once

#include <atomic>

namespace run {

const std::atomic<bool>& stop_requested();
void catch_interrupts();  // installs the handlers (idempotent)

}  // namespace run
