// Ctrl-C for processes that own sessions or server processes (the agent, the trainer's RoboCup
// runs): SIGINT and SIGTERM raise a flag that the loops poll, so players say goodbye, servers
// are stopped and a run's last checkpoint stays its resume point.
#pragma once

#include <atomic>

namespace rcss {

const std::atomic<bool>& stop_requested();
void catch_interrupts();  // installs the handlers (idempotent)

// SIGCONT is the first signal mpirun sends the ranks when it ends a job (Ctrl-C or SIGTERM to
// mpirun): SIGTERM follows a second later and SIGKILL a second after that, which a run cannot
// rely on outliving. Rank 0 therefore saves on SIGCONT. A SIGCONT after a stop (Ctrl-Z, fg)
// costs one early save and nothing else.
void catch_continue();     // installs the handler (idempotent)
bool take_save_request();  // true once for each SIGCONT since the last call

}  // namespace rcss
