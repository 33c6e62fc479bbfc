#include "mien/base/remembered_checksum.hpp"

#include <sys/stat.h>

#include <ctime>
#include <mutex>
#include <unordered_map>

#include "mien/base/checksum.hpp"

namespace mien {
namespace {

struct Status {
  dev_t device;
  ino_t inode;
  off_t size;
  timespec modified;
  timespec changed;

  bool operator==(const Status& o) const {
    return device == o.device && inode == o.inode && size == o.size &&
           modified.tv_sec == o.modified.tv_sec && modified.tv_nsec == o.modified.tv_nsec &&
           changed.tv_sec == o.changed.tv_sec && changed.tv_nsec == o.changed.tv_nsec;
  }
};

struct Remembered {
  Status status;
  uint32_t checksum;
};

// Enough for every sidecar and reference of the shots a host has open.
constexpr size_t kMaxRemembered = 1024;
constexpr time_t kRacySeconds = 2;

std::mutex mutex;
std::unordered_map<std::string, Remembered> remembered;

}  // namespace

uint32_t remembered_crc32_of_file(const std::string& path) {
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0 || !S_ISREG(before.st_mode))
    return crc32_of_file(path);  // its error names the fault
  const Status status{before.st_dev, before.st_ino, before.st_size, before.st_mtim, before.st_ctim};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto found = remembered.find(path);
    if (found != remembered.end() && found->second.status == status) return found->second.checksum;
  }
  const time_t read_at = std::time(nullptr);
  const uint32_t checksum = crc32_of_file(path);
  const bool settled = status.modified.tv_sec + kRacySeconds < read_at &&
                       status.changed.tv_sec + kRacySeconds < read_at;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!settled) {
    remembered.erase(path);
    return checksum;
  }
  if (remembered.size() >= kMaxRemembered) remembered.clear();
  remembered[path] = {status, checksum};
  return checksum;
}

}  // namespace mien
