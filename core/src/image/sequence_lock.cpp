#include "mien/image/sequence_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mien/base/error.hpp"

namespace mien {

std::string SequenceLock::lock_path(const FrameSequence& sequence) {
  // The prefix of "out/shot.####.exr" is "out/shot.": its folder "out/", its name "shot.".
  const std::string text = sequence.prefix();
  const size_t slash = text.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : text.substr(0, slash + 1);
  const std::string stem = slash == std::string::npos ? text : text.substr(slash + 1);
  return folder + "." + stem + std::string(static_cast<size_t>(sequence.padding()), '#') +
         sequence.suffix() + ".mien-lock";
}

SequenceLock::SequenceLock(const FrameSequence& sequence) {
  const std::string path = lock_path(sequence);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error({sequence.pattern(), {}, {}},
                "cannot create the sequence's lock file '" + path + "': " + std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw Error({sequence.pattern(), {}, {}}, "cannot lock '" + path + "': " + reason);
  }
}

SequenceLock::~SequenceLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the lock
}

}  // namespace mien
