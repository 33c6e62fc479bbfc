#include "mien/ofx/sequence_snapshot.hpp"

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"

namespace mien::ofx {

namespace fs = std::filesystem;

void SequenceSnapshot::begin() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++depth_;
}

void SequenceSnapshot::end() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (depth_ > 0 && --depth_ == 0) pinned_.clear();
}

void SequenceSnapshot::check(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (depth_ == 0) return;
  std::error_code error;
  Stamp now;
  now.size = fs::file_size(path, error);
  if (error) throw Error({path, std::nullopt, ""}, "cannot read the sidecar: " + error.message());
  now.time = fs::last_write_time(path, error);
  const auto found = pinned_.find(path);
  if (found != pinned_.end() && found->second.size == now.size && found->second.time == now.time)
    return;
  now.checksum = crc32_of_file(path);
  if (found == pinned_.end()) {
    pinned_.emplace(path, now);
    return;
  }
  if (now.checksum != found->second.checksum)
    throw Error({path, std::nullopt, ""},
                "changed while the host rendered a sequence with it: the frames before this one "
                "were rendered from its previous content; render the whole sequence again");
  found->second = now;  // touched, same bytes
}

}  // namespace mien::ofx
