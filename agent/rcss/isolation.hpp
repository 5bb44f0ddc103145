// Network isolation for rcssserver processes of our own. rcssserver binds its ports on every
// interface and has no option to bind loopback only, so anyone who can reach the machine could
// join a training pitch. A process that calls isolate_network() before it starts any thread
// moves into a network namespace of its own with only a loopback interface: the servers it
// starts inherit it, and its pitch clients reach them there, but nothing outside does.
//
// As root this is unshare(CLONE_NEWNET); otherwise an unprivileged user namespace is made
// first (where the kernel allows it), mapping the user to itself. The whole process moves, so
// a process that must also talk to the network (an MPI worker) cannot use it as it is.
#pragma once

#include <string>

#include "brain/word_table.hpp"

namespace rcss {

enum class Isolation { Off, Preferred, Required };
inline constexpr brain::WordTable<Isolation, 3> kIsolationWords{{"off", "preferred", "required"}};

struct IsolationResult {
  bool isolated = false;
  std::string detail;  // how, or why not
};

// Must run while the process has one thread. Preferred: returns with isolated false and the
// reason when the kernel refuses; Required: throws std::runtime_error with the reason. A
// failure after the process has left its namespaces throws in either mode.
IsolationResult isolate_network(Isolation mode);

// A network namespace with only a loopback interface, which threads enter for a while: for a
// process that must keep the host's network (an MPI rank) but start servers nobody else can
// reach. A socket stays in the namespace it was made in, and a child process starts in the
// namespace of the thread that starts it. Needs CAP_SYS_ADMIN (root): an unprivileged user
// namespace would have to take the whole, single-threaded process.
class PrivateNetwork {
 public:
  // Throws std::runtime_error with the kernel's reason when it refuses.
  PrivateNetwork();
  ~PrivateNetwork();
  PrivateNetwork(const PrivateNetwork&) = delete;
  PrivateNetwork& operator=(const PrivateNetwork&) = delete;

  // While it lives, the calling thread is in the namespace (sockets, servers it starts).
  class Scope {
   public:
    explicit Scope(const PrivateNetwork* network);  // nullptr: stays where it is
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    int home_ = -1;  // the thread's own namespace, to go back to
  };

 private:
  int fd_ = -1;
};

}  // namespace rcss
