#include "mien/model/model_cache.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "mien/base/error.hpp"
#include "mien/model/model_file.hpp"

namespace mien {
namespace {

// What tells one version of a file from another without reading it.
struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  off_t size = 0;
  long long modified_ns = 0;
  bool operator==(const FileIdentity& other) const {
    return device == other.device && inode == other.inode && size == other.size &&
           modified_ns == other.modified_ns;
  }
};

FileIdentity identify(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0)
    throw Error({path, std::nullopt, ""},
                std::string("cannot read the model: ") + std::strerror(errno));
  return {status.st_dev, status.st_ino, status.st_size,
          static_cast<long long>(status.st_mtim.tv_sec) * 1000000000LL + status.st_mtim.tv_nsec};
}

struct Entry {
  FileIdentity identity;
  std::weak_ptr<const FaceModel> model;
};

struct Cache {
  std::mutex mutex;
  std::map<std::string, Entry> entries;
  std::shared_ptr<const FaceModel> last_asked;  // kept alive for a per-frame host's next instance
  int reads = 0;
};

Cache& cache() {
  static Cache* instance = new Cache;  // never destroyed: nodes may ask during static teardown
  return *instance;
}

}  // namespace

std::shared_ptr<const FaceModel> shared_face_model(const std::string& path) {
  std::error_code error;
  std::string key = std::filesystem::weakly_canonical(path, error).string();
  if (error || key.empty()) key = path;
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  const FileIdentity identity = identify(path);
  Entry& entry = c.entries[key];
  std::shared_ptr<const FaceModel> model = entry.model.lock();
  if (!model || !(entry.identity == identity)) {
    model = std::make_shared<const FaceModel>(read_face_model(path));
    ++c.reads;
    entry = {identity, model};
  }
  c.last_asked = model;
  return model;
}

int shared_face_model_reads() {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.reads;
}

}  // namespace mien
