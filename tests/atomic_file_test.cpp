// Atomic replacement: a write that fails midway (a full disk, simulated by a file-size
// limit in a child process) or cannot start leaves the previous file intact and no
// temporary file behind.
#include "mien/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <iterator>

#include "mien/error.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

using test::file_bytes;

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFileTest, ReplacesTheFileWhole) {
  test::TempDir dir;
  write_file_atomic((dir / "a.json").string(), "first");
  write_file_atomic((dir / "a.json").string(), "second, longer");
  EXPECT_EQ(file_bytes(dir / "a.json"), "second, longer");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFileTest, WriteThatRunsOutOfSpaceLeavesThePreviousFileIntact) {
  test::TempDir dir;
  const fs::path target = dir / "shot.fit.json";
  const std::string previous(10000, 'p');
  write_file_atomic(target.string(), previous);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // A 4 KB file-size limit: the 1 MB write fails partway, as on a full disk.
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomic(target.string(), std::string(1 << 20, 'n'));
      _exit(0);  // the write claimed success
    } catch (const Error& error) {
      _exit(std::string(error.what()).find("shot.fit.json") != std::string::npos ? 3 : 4);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3)
      << "0: the failed write was not reported; 4: the error did not name the file";
  EXPECT_EQ(file_bytes(target), previous);
  EXPECT_EQ(entries(dir.path()), 1u) << "a temporary file was left behind";
}

TEST(AtomicFileTest, WriteIntoAMissingFolderFailsNamingTheFile) {
  test::TempDir dir;
  const std::string target = (dir / "no/such/folder/frame.json").string();
  try {
    write_file_atomic(target, "x");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, target);
  }
  EXPECT_EQ(entries(dir.path()), 0u);
}

}  // namespace
}  // namespace mien
