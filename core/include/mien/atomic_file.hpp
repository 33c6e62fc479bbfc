// Atomic replacement of a file: write to a temporary name in the same folder, then rename
// it over the target. A rename within one file system is atomic on POSIX, so readers see
// either the old file or the complete new one, never a partial write, and a failed write
// leaves the old file untouched.
#pragma once

#include <string>

namespace mien {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target_path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write. Same folder and extension as the target, so writers that pick a
  // format by extension (OpenImageIO) pick the right one; hidden by a leading dot.
  const std::string& temporary_path() const { return temporary_path_; }
  const std::string& target_path() const { return target_path_; }

  // Flushes the temporary file to disk and renames it over the target.
  void commit();

 private:
  std::string target_path_;
  std::string temporary_path_;
  bool committed_ = false;
};

// Writes `contents` to `path` through an AtomicFile.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace mien
