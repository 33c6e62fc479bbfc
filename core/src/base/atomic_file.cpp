#include "mien/base/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <system_error>

#include "mien/base/error.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

std::string strerror_text(int number) { return std::strerror(number); }

// This machine's name reduced to [A-Za-z0-9_], so that it cannot be mistaken for the
// dashes and dots that separate the parts of a temporary file's name.
const std::string& host_tag() {
  static const std::string tag = [] {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return std::string("host");
    std::string text(name);
    for (char& c : text)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return text;
  }();
  return tag;
}

std::string unique_temporary_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string tag = ".mien-tmp-" + host_tag() + "-" + std::to_string(::getpid()) + "-" +
                          std::to_string(counter.fetch_add(1));
  fs::path name = "." + target.stem().string() + tag + target.extension().string();
  return (target.parent_path() / name).string();
}

const char* kind_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// fsync by path, so the data is on disk before the rename makes it visible.
void sync_to_disk(const std::string& path, const std::string& target) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw Error({target, {}, {}}, "cannot reopen temporary file: " + strerror_text(errno));
  const int status = ::fsync(fd);
  const int saved_errno = errno;
  ::close(fd);
  if (status != 0)
    throw Error({target, {}, {}}, "cannot flush to disk: " + strerror_text(saved_errno));
}

bool all_digits(const std::string& text) {
  return !text.empty() && text.size() <= 9 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The PID of a temporary file of this host, ".NAME.mien-tmp-HOST-PID-N[.EXT]"; -1 for any
// other name. Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.
long temporary_owner(const std::string& file) {
  const std::string tag = ".mien-tmp-";
  const size_t at = file.rfind(tag);
  if (file.empty() || file[0] != '.' || at == std::string::npos || at == 0) return -1;
  const std::string rest = file.substr(at + tag.size());  // HOST-PID-N[.EXT]
  const size_t dash1 = rest.find('-');
  const size_t dash2 = dash1 == std::string::npos ? dash1 : rest.find('-', dash1 + 1);
  if (dash2 == std::string::npos || rest.substr(0, dash1) != host_tag()) return -1;
  const std::string pid = rest.substr(dash1 + 1, dash2 - dash1 - 1);
  const std::string counter = rest.substr(dash2 + 1, rest.find('.', dash2) - dash2 - 1);
  return all_digits(pid) && all_digits(counter) ? std::stol(pid) : -1;
}

bool process_is_gone(long pid) {
  if (pid <= 0 || pid == ::getpid()) return false;
  // EPERM: it runs, as another user. Only ESRCH says that no such process exists.
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string resolve_output_path(const std::string& path) {
  const ErrorContext where{path, {}, {}};
  if (path.empty()) throw Error(where, "an output path is empty");
  if (path == "-")
    throw Error(where,
                "mien does not write outputs to standard output; give a file name (./- for a "
                "file named '-')");
  fs::path at = path;
  // 40 links, as Linux's own limit (ELOOP).
  for (int hops = 0; hops <= 40; ++hops) {
    struct stat info {};
    if (::lstat(at.c_str(), &info) != 0) {
      if (errno != ENOENT) throw Error(where, "cannot inspect the output: " + strerror_text(errno));
      // A missing name: its folder must exist (and be a folder) for the write to start.
      const fs::path folder = at.parent_path().empty() ? fs::path(".") : at.parent_path();
      std::error_code error;
      if (!fs::is_directory(folder, error))
        throw Error(where, "cannot write: the folder '" + folder.string() + "' does not exist");
      return at.string();
    }
    if (S_ISLNK(info.st_mode)) {
      std::error_code error;
      const fs::path link = fs::read_symlink(at, error);
      if (error) throw Error(where, "cannot read the symbolic link: " + error.message());
      at = link.is_absolute() ? link : at.parent_path() / link;
      continue;
    }
    if (S_ISREG(info.st_mode)) return at.string();
    const std::string resolved = at.string() == path ? "" : " ('" + at.string() + "')";
    throw Error(where, std::string("is ") + kind_name(info.st_mode) + resolved +
                           ": outputs are written to regular files only (docs/reliability.md)");
  }
  throw Error(where, "too many levels of symbolic links");
}

int remove_stale_temporaries(const std::string& folder) {
  static std::mutex mutex;
  static std::set<std::string> done;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!done.insert(folder).second) return 0;
  }
  int removed = 0;
  std::error_code error;
  for (fs::directory_iterator it(folder.empty() ? "." : folder, error), end; !error && it != end;
       it.increment(error)) {
    const std::string file = it->path().filename().string();
    if (file.find(".mien-tmp-") == std::string::npos) continue;
    const long owner = temporary_owner(file);
    if (owner < 0 || !process_is_gone(owner)) continue;
    std::error_code ignored;
    if (it->is_regular_file(ignored) && fs::remove(it->path(), ignored)) ++removed;
  }
  return removed;
}

AtomicFile::AtomicFile(std::string target_path)
    : target_path_(std::move(target_path)), resolved_path_(resolve_output_path(target_path_)) {
  temporary_path_ = unique_temporary_name(resolved_path_);
  struct stat info {};
  if (::stat(resolved_path_.c_str(), &info) == 0) previous_mode_ = info.st_mode & 07777;
  remove_stale_temporaries(fs::path(resolved_path_).parent_path().string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_path_, ignored);
  }
}

void AtomicFile::commit() {
  sync_to_disk(temporary_path_, target_path_);
  if (previous_mode_ >= 0) ::chmod(temporary_path_.c_str(), static_cast<mode_t>(previous_mode_));
  std::error_code error;
  fs::rename(temporary_path_, resolved_path_, error);
  if (error) throw Error({target_path_, {}, {}}, "cannot replace file: " + error.message());
  committed_ = true;
}

void write_file_atomic(const std::string& path, const void* data, size_t size) {
  AtomicFile file(path);
  const int fd = ::open(file.temporary_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error({path, {}, {}}, "cannot create: " + strerror_text(errno));
  const char* bytes = static_cast<const char*>(data);
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, bytes + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? strerror_text(errno) : "no space written";
      ::close(fd);
      throw Error({path, {}, {}}, "write failed: " + reason);
    }
    written += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) throw Error({path, {}, {}}, "write failed: " + strerror_text(errno));
  file.commit();
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  write_file_atomic(path, contents.data(), contents.size());
}

}  // namespace mien
