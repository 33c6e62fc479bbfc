#include "mien/base/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mien/base/error.hpp"

namespace mien {
namespace {

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "this machine";
  return name;
}

// Who holds the lock, as its file records it (a holder from before this record: unknown).
std::string recorded_holder(int fd) {
  char text[512] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<size_t>(n)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "another process" : holder;
}

}  // namespace

RunLock::RunLock(const std::string& lock_file, const std::string& subject,
                 const std::string& holder, IfHeld if_held) {
  fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error({subject, {}, {}},
                "cannot create the lock file '" + lock_file + "': " + std::strerror(errno));
  const int operation = LOCK_EX | (if_held == IfHeld::refuse ? LOCK_NB : 0);
  while (::flock(fd_, operation) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    const std::string in_the_way = error == EWOULDBLOCK ? recorded_holder(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw Error({subject, {}, {}}, "is in use by another run (" + in_the_way +
                                         "): wait for it to end, or choose another");
    throw Error({subject, {}, {}}, "cannot lock '" + lock_file + "': " + std::strerror(error));
  }
  // Ours now: say so, for a run this one keeps out.
  const std::string record =
      holder + ", process " + std::to_string(::getpid()) + " on " + this_host() + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t written = ::pwrite(fd_, record.data(), record.size(), 0);
    (void)written;  // the record only improves a message; the lock holds without it
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the lock
}

}  // namespace mien
