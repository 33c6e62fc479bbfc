#include "mien/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "mien/error.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

std::string unique_temporary_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string tag =
      ".mien-tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  fs::path name = "." + target.stem().string() + tag + target.extension().string();
  return (target.parent_path() / name).string();
}

// fsync by path, so the data is on disk before the rename makes it visible.
void sync_to_disk(const std::string& path, const std::string& target) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw Error({target, {}, {}},
                "cannot reopen temporary file: " + std::string(std::strerror(errno)));
  const int status = ::fsync(fd);
  const int saved_errno = errno;
  ::close(fd);
  if (status != 0)
    throw Error({target, {}, {}},
                "cannot flush to disk: " + std::string(std::strerror(saved_errno)));
}

}  // namespace

AtomicFile::AtomicFile(std::string target_path)
    : target_path_(std::move(target_path)), temporary_path_(unique_temporary_name(target_path_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_path_, ignored);
  }
}

void AtomicFile::commit() {
  sync_to_disk(temporary_path_, target_path_);
  std::error_code error;
  fs::rename(temporary_path_, target_path_, error);
  if (error) throw Error({target_path_, {}, {}}, "cannot replace file: " + error.message());
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  const int fd = ::open(file.temporary_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error({path, {}, {}}, "cannot create: " + std::string(std::strerror(errno)));
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd);
      throw Error({path, {}, {}}, "write failed: " + reason);
    }
    written += static_cast<size_t>(n);
  }
  if (::close(fd) != 0)
    throw Error({path, {}, {}}, "write failed: " + std::string(std::strerror(errno)));
  file.commit();
}

}  // namespace mien
