#include "mien/base/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mien/base/error.hpp"

namespace mien {
namespace {

std::string size_text(uint64_t bytes) {
  return bytes >= (1ull << 30) ? std::to_string(bytes >> 30) + " GiB"
                               : std::to_string(bytes >> 20) + " MiB";
}

// Closes the descriptor on every path out, thrown or not.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_text_file(const std::string& path, uint64_t max_bytes) {
  const ErrorContext where{path, {}, {}};
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw Error(where, std::string("cannot open: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    throw Error(where, std::string("cannot inspect: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw Error(where, "is a directory, not a file");
  if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode))
    throw Error(where, "is a device or socket, not a file");
  const auto too_large = [&] {
    return Error(where, "is larger than the " + size_text(max_bytes) +
                            " limit for this kind of file (docs/reliability.md)");
  };
  if (S_ISREG(info.st_mode) && static_cast<uint64_t>(info.st_size) > max_bytes) throw too_large();

  std::string text;
  if (S_ISREG(info.st_mode)) text.reserve(static_cast<size_t>(info.st_size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(where, std::string("read failed: ") + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<uint64_t>(n) > max_bytes) throw too_large();
    text.append(chunk, static_cast<size_t>(n));
  }
  return text;
}

}  // namespace mien
