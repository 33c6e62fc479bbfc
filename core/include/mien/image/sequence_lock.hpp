// One writer at a time for an output sequence. Each frame is replaced atomically on its
// own, but two runs writing the frames of one pattern at once would leave a mix of both;
// with this lock held for the whole sequence, the runs take turns and the one that runs
// last leaves every frame it writes complete and its own (docs/reliability.md).
//
// The lock is an advisory flock(2) on ".NAME.mien-lock" beside the frames (NAME the
// pattern's file name with its frame token as #s, so shot.####.pts and shot.%04d.pts
// share it). The lock file stays (removing it would race with a waiting writer); the
// kernel drops the lock when its process ends, killed or not.
#pragma once

#include <memory>
#include <string>

#include "mien/base/run_lock.hpp"
#include "mien/image/frame_sequence.hpp"

namespace mien {

class SequenceLock {
 public:
  // Waits until no other process holds the lock of `sequence` (or, with IfHeld::refuse,
  // throws mien::Error naming the pattern and the run that holds it). Throws mien::Error
  // naming the pattern when the lock file cannot be created (a missing or read-only folder).
  // `holder` is recorded in the lock file for such messages (mien/base/run_lock.hpp).
  explicit SequenceLock(const FrameSequence& sequence,
                        RunLock::IfHeld if_held = RunLock::IfHeld::wait,
                        const std::string& holder = "mien");
  SequenceLock(const SequenceLock&) = delete;
  SequenceLock& operator=(const SequenceLock&) = delete;

  // Where the lock lives (for messages and tests).
  static std::string lock_path(const FrameSequence& sequence);

 private:
  RunLock lock_;
};

}  // namespace mien
