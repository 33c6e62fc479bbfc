// Atomic replacement of a file: write to a temporary name in the same folder, then rename
// it over the target. A rename within one file system is atomic on POSIX, so readers see
// either the old file or the complete new one, never a partial write, and a failed write
// leaves the old file untouched.
//
// What an output path may be (docs/reliability.md, "Output paths"):
//  - a regular file or a missing name in an existing folder: replaced atomically;
//  - a symbolic link: followed to its final target, which is replaced atomically (the
//    temporary file lives in the target's folder, so the rename stays on one file system
//    and the link itself is kept);
//  - anything else (a directory, a device such as /dev/null, a FIFO, a socket) is refused
//    with an error, and so is "-": mien never writes an output to standard output.
#pragma once

#include <cstddef>
#include <string>

namespace mien {

// The file that writing `path` replaces: `path` itself, or the final target of a chain of
// symbolic links. Throws mien::Error naming `path` when it is not something an output may
// be (see above) or its folder does not exist. Commands call it before their work starts,
// so a bad output path fails in a second, not after a fit of minutes.
std::string resolve_output_path(const std::string& path);

class AtomicFile {
 public:
  // Resolves the target (resolve_output_path) and removes stale temporary files of dead
  // mien processes from its folder (remove_stale_temporaries).
  explicit AtomicFile(std::string target_path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write. Same folder and extension as the (resolved) target, so writers that
  // pick a format by extension (OpenImageIO) pick the right one; hidden by a leading dot.
  const std::string& temporary_path() const { return temporary_path_; }
  const std::string& target_path() const { return target_path_; }

  // Flushes the temporary file to disk and renames it over the target. An existing
  // target's permission bits carry over to the new file.
  void commit();

 private:
  std::string target_path_;    // as the caller gave it: what errors name
  std::string resolved_path_;  // what the rename replaces
  std::string temporary_path_;
  int previous_mode_ = -1;  // permission bits of the file replaced; -1 when there was none
  bool committed_ = false;
};

// Writes `contents` to `path` through an AtomicFile, checking every write and the close.
void write_file_atomic(const std::string& path, const std::string& contents);
void write_file_atomic(const std::string& path, const void* data, size_t size);

// Temporary files are named ".NAME.mien-tmp-HOST-PID-N.EXT". Removes those in `folder`
// whose HOST is this machine and whose process PID no longer runs: what a killed write
// left behind. Files of live processes, and of other machines sharing the folder (a farm's
// output folder on NFS), are left alone. Runs once per folder per process; returns how
// many files it removed.
int remove_stale_temporaries(const std::string& folder);

}  // namespace mien
