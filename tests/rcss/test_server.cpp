// Child processes of ours (rcssserver and whatever a wrapper starts) end with us: by stop(), by
// the destructor, and when this process dies without cleaning up. No server needed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rcss/server.hpp"
#include "support/processes.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test_support::gone;
using test_support::gone_within;

// The pid a shell child wrote into `file` (waits for it).
pid_t read_pid(const fs::path& file) {
  for (int i = 0; i < 300; ++i) {
    std::ifstream in(file);
    pid_t pid = 0;
    if (in >> pid && pid > 0) return pid;
    std::this_thread::sleep_for(10ms);
  }
  return -1;
}

TEST(ChildProcess, StopEndsTheWholeGroup) {
  test_support::ScratchDir dir("fs-child-group");
  const fs::path pidfile = dir.path() / "grandchild.pid";
  pid_t grandchild = -1;
  {
    // A wrapper: its own child, then waiting on it, as `RCSSSERVER=wrapper.sh` would.
    rcss::ChildProcess child({"/bin/sh", "-c", "sleep 100 & echo $! > " + pidfile.string() + "; wait"}, {},
                             dir.path(), "log.txt");
    grandchild = read_pid(pidfile);
    ASSERT_GT(grandchild, 0);
    EXPECT_FALSE(gone(grandchild));
    EXPECT_TRUE(child.running());
  }  // the destructor stops it
  EXPECT_TRUE(gone_within(grandchild, 1s)) << "the wrapper's child outlived stop()";
}

TEST(ChildProcess, NothingOutlivesAnOwnerKilledWithoutCleanup) {
  test_support::ScratchDir dir("fs-child-lifeline");
  const fs::path pidfile = dir.path() / "child.pid", scratch = dir.path() / "scratch";
  fs::create_directories(scratch);
  const pid_t owner = ::fork();
  ASSERT_GE(owner, 0);
  if (owner == 0) {  // the owner: starts a child, then dies as by kill -9 (no destructors)
    try {
      static rcss::ChildProcess child({"/bin/sh", "-c", "echo $$ > " + pidfile.string() + "; exec sleep 100"},
                                      {}, dir.path(), "log.txt", scratch);
      if (read_pid(pidfile) <= 0) ::_exit(2);
    } catch (...) {
      ::_exit(3);
    }
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ::waitpid(owner, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "owner exited with " << WEXITSTATUS(status);
  const pid_t child = read_pid(pidfile);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(gone_within(child, 2s)) << "the child outlived its owner";
  for (int i = 0; i < 100 && fs::exists(scratch); ++i) std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(fs::exists(scratch)) << "the scratch folder outlived its owner";
}

// Messages about a server that died (the watchdog's) name the pid it ran as, never -1.
TEST(ChildProcess, KeepsItsPidForMessagesAfterItEnded) {
  test_support::ScratchDir dir("fs-child-pid");
  rcss::ChildProcess child({"/bin/true"}, {}, dir.path(), "log.txt");
  const pid_t pid = child.pid();
  EXPECT_EQ(child.wait(2s), std::optional<int>(0));
  EXPECT_FALSE(child.running());
  EXPECT_GT(pid, 0);
  EXPECT_EQ(child.pid(), pid);
}

TEST(ChildProcess, AMissingProgramIsAClearError) {
  test_support::ScratchDir dir("fs-child-missing");
  try {
    rcss::ChildProcess child({(dir.path() / "no-such-program").string()}, {}, dir.path(), "log.txt");
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start " + (dir.path() / "no-such-program").string()),
              std::string::npos)
        << e.what();
  }
}

TEST(ScratchFolders, ThoseOfDeadOwnersAreRemovedOnTheNextStart) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = fs::temp_directory_path() / ("fs-rcss-stale-" + std::to_string(::getpid()));
  const fs::path live = fs::temp_directory_path() / ("fs-rcss-live-" + std::to_string(::getpid()));
  for (const auto& [dir, owner] : {std::pair{stale, dead}, std::pair{live, ::getpid()}}) {
    fs::create_directories(dir);
    std::ofstream(dir / "owner") << owner << "\n";
  }
  rcss::server_version("/bin/true");  // any server start makes a scratch folder
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(live);
}

}  // namespace
