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

#include "mien/image/frame_sequence.hpp"

namespace mien {

class SequenceLock {
 public:
  // Waits until no other process holds the lock of `sequence`. Throws mien::Error naming
  // the pattern when the lock file cannot be created (a missing or read-only folder).
  explicit SequenceLock(const FrameSequence& sequence);
  ~SequenceLock();
  SequenceLock(const SequenceLock&) = delete;
  SequenceLock& operator=(const SequenceLock&) = delete;

  // Where the lock lives (for messages and tests).
  static std::string lock_path(const FrameSequence& sequence);

 private:
  int fd_ = -1;
};

}  // namespace mien
