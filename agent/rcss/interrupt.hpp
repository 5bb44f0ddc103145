// Ctrl-C for processes that own sessions or server processes (the agent, the trainer's RoboCup
// runs): SIGINT and SIGTERM raise a flag that the loops poll, so players say goodbye, servers
// are stopped and a run's last checkpoint stays its resume point.
#pragma once

#include <atomic>

namespace rcss {

const std::atomic<bool>& stop_requested();
void catch_interrupts();  // installs the handlers (idempotent)

}  // namespace rcss
