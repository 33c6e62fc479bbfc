// One run at a time (mien/base/run_lock.hpp), between two real processes: a run that finds
// the lock held is refused naming the holder's process, waits its turn when told to, and
// takes the lock once the holder has ended, killed or not.
#include "mien/base/run_lock.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "mien/base/error.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

// A child process that takes the lock, says so through a pipe, and holds it until killed.
pid_t hold_in_child(const std::string& lock_file) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(ready[0]);
    const RunLock lock(lock_file, "the work", "mien edit", RunLock::IfHeld::refuse);
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(2);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char byte = 0;
  const bool taken = ::read(ready[0], &byte, 1) == 1;
  ::close(ready[0]);
  return taken ? child : -1;
}

TEST(RunLock, ASecondRunIsRefusedNamingTheFirstsProcessAndGoesOnceItEnds) {
  test::TempDir dir;
  const std::string lock_file = (dir / ".mien-edit.mien-lock").string();
  const pid_t child = hold_in_child(lock_file);
  ASSERT_GT(child, 0);
  try {
    const RunLock second(lock_file, "work", "mien edit", RunLock::IfHeld::refuse);
    ADD_FAILURE() << "the lock was taken twice";
  } catch (const Error& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("work: is in use by another run (mien edit, process " +
                        std::to_string(child) + " on "),
              std::string::npos)
        << text;
  }
  // Killed: the kernel drops its lock, and the next run takes it (and records itself).
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_NO_THROW(RunLock(lock_file, "work", "mien blend", RunLock::IfHeld::refuse));
}

TEST(RunLock, AWaitingRunTakesItsTurn) {
  test::TempDir dir;
  const std::string lock_file = (dir / ".out.####.exr.mien-lock").string();
  const pid_t child = hold_in_child(lock_file);
  ASSERT_GT(child, 0);
  // The holder ends a moment after this run starts waiting.
  const pid_t killer = ::fork();
  if (killer == 0) {
    ::usleep(200000);
    ::kill(child, SIGKILL);
    ::_exit(0);
  }
  EXPECT_NO_THROW(RunLock(lock_file, "out", "mien", RunLock::IfHeld::wait));
  ::waitpid(killer, nullptr, 0);
  ::waitpid(child, nullptr, 0);
}

TEST(RunLock, AFolderThatDoesNotExistIsNamed) {
  try {
    const RunLock lock("/nonexistent/folder/.x.mien-lock", "/nonexistent/folder", "mien",
                       RunLock::IfHeld::refuse);
    ADD_FAILURE() << "a lock in a missing folder";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what())
                  .find("cannot create the lock file '/nonexistent/folder/.x.mien-lock'"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace mien
