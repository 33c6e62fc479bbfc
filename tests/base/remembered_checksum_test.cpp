// The remembered file checksum (what a plug-in's per-tile reference checks use): it must
// see every change a recomputed checksum sees, even one that puts the file's times back.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/remembered_checksum.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

void write_in_place(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Sets the file's modification time back to `when` (its change time moves on regardless).
void set_modified(const fs::path& path, const timespec& when) {
  const timespec times[2] = {when, when};
  ASSERT_EQ(::utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

timespec modified(const fs::path& path) {
  struct stat status {};
  EXPECT_EQ(::stat(path.c_str(), &status), 0);
  return status.st_mtim;
}

uint32_t crc(const std::string& text) { return crc32_of(text.data(), text.size()); }

TEST(RememberedChecksum, SeesEveryChangeOfContent) {
  const test::TempDir dir;
  const fs::path path = dir / "fit.json";

  // Just written: a rewrite of the same size in the same tick, times put back, is still seen.
  write_in_place(path, "aaaa");
  const timespec first = modified(path);
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("aaaa"));
  write_in_place(path, "bbbb");
  set_modified(path, first);
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("bbbb"));

  // Settled (its times well past): now remembered, and still every change is seen.
  std::this_thread::sleep_for(std::chrono::milliseconds(3100));
  const timespec settled = modified(path);
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("bbbb"));
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("bbbb"));
  write_in_place(path, "cccc");  // in place, the same size, the modification time put back
  set_modified(path, settled);
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("cccc"));
  const fs::path replacement = dir / "fit.json.tmp";  // replaced whole: another inode
  write_in_place(replacement, "dddd");
  set_modified(replacement, settled);
  fs::rename(replacement, path);
  EXPECT_EQ(remembered_crc32_of_file(path.string()), crc("dddd"));

  fs::remove(path);
  EXPECT_THROW(remembered_crc32_of_file(path.string()), Error);
  EXPECT_THROW(remembered_crc32_of_file(dir.path().string()), Error) << "a folder";
}

}  // namespace
}  // namespace mien
