// One run at a time over what a run writes as a whole: a sequence of frames, or a work folder
// whose sidecars and frames belong together. Two `mien edit` runs into one --work folder mixed
// their edits (the first exited 0 with the second's frames), and two `mien blend` runs into one
// -o mixed their frames.
//
// The lock is an advisory flock(2) on a lock file, which records who holds it ("mien edit,
// process 1234 on host"), so that a refused run can name the run in its way. The file stays
// (removing it would race with a waiting run); the kernel drops the lock when its process
// ends, killed or not. flock locks belong to an open file: a process must not take one lock
// twice (the second would wait for the first forever).
#pragma once

#include <string>

namespace mien {

class RunLock {
 public:
  enum class IfHeld {
    wait,    // take turns: the run that goes last leaves every file it writes its own
    refuse,  // throw mien::Error naming `subject` and the holder
  };
  // `lock_file` is created if missing; `subject` is what errors name (a pattern, a folder);
  // `holder` says who takes it ("mien blend"). Throws mien::Error naming `subject` when the
  // lock file cannot be created (a missing or read-only folder).
  RunLock(const std::string& lock_file, const std::string& subject, const std::string& holder,
          IfHeld if_held);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mien
