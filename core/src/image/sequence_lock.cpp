#include "mien/image/sequence_lock.hpp"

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

SequenceLock::SequenceLock(const FrameSequence& sequence, RunLock::IfHeld if_held,
                           const std::string& holder)
    : lock_(lock_path(sequence), sequence.pattern(), holder, if_held) {}

}  // namespace mien
