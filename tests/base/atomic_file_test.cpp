// Atomic replacement: a write that fails midway (a full disk, simulated by a file-size
// limit in a child process) or cannot start leaves the previous file intact and no
// temporary file behind.
#include "mien/base/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/stat.h>

#include <cctype>
#include <csignal>
#include <fstream>
#include <iterator>

#include "gmock/gmock.h"
#include "mien/base/error.hpp"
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

using ::testing::HasSubstr;

// The message of the mien::Error that writing `path` throws ("" when the write succeeds).
std::string write_refusal(const std::string& path) {
  try {
    write_file_atomic(path, "new");
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, path);
    return error.message();
  }
  return "";
}

// Rule 1 of docs/reliability.md: a FIFO, a directory or "-" at the output path is refused,
// and left as it was (the rename used to replace a device node with a regular file).
TEST(AtomicFileTest, OutputThatIsNotARegularFileIsRefusedAndLeftAsItWas) {
  test::TempDir dir;
  const fs::path fifo = dir / "pipe.json", folder = dir / "folder.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_directory(folder);
  EXPECT_THAT(write_refusal(fifo.string()), HasSubstr("is a FIFO"));
  EXPECT_THAT(write_refusal(folder.string()), HasSubstr("is a directory"));
  EXPECT_THAT(write_refusal("-"), HasSubstr("standard output"));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_EQ(entries(dir.path()), 2u);
  // A link to a FIFO is judged by what it points to.
  fs::create_symlink(fifo, dir / "link.json");
  EXPECT_THAT(write_refusal((dir / "link.json").string()), HasSubstr("is a FIFO"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  // /dev/null is a character device: refused the same way. Asked of resolve_output_path
  // only, which never writes: a regression must not cost the test machine its /dev/null.
  try {
    resolve_output_path("/dev/null");
    ADD_FAILURE() << "/dev/null accepted as an output";
  } catch (const Error& error) {
    EXPECT_THAT(error.message(), HasSubstr("character device"));
  }
}

TEST(AtomicFileTest, SymbolicLinkIsWrittenThroughToItsTarget) {
  test::TempDir dir;
  fs::create_directories(dir / "store");
  fs::create_directories(dir / "shot");
  write_file_atomic((dir / "store/fit.json").string(), "old");
  ::chmod((dir / "store/fit.json").c_str(), 0600);
  fs::create_symlink("../store/fit.json", dir / "shot/fit.json");  // relative, as users make them
  write_file_atomic((dir / "shot/fit.json").string(), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "shot/fit.json")) << "the link was replaced by a file";
  EXPECT_EQ(file_bytes(dir / "store/fit.json"), "new");
  EXPECT_EQ(fs::status(dir / "store/fit.json").permissions() & fs::perms::all, fs::perms(0600))
      << "the replaced file's permissions carry over";
  EXPECT_EQ(entries(dir / "store"), 1u);
  EXPECT_EQ(entries(dir / "shot"), 1u);
  // A dangling link creates its target.
  fs::create_symlink("../store/new.json", dir / "shot/new.json");
  write_file_atomic((dir / "shot/new.json").string(), "made");
  EXPECT_EQ(file_bytes(dir / "store/new.json"), "made");
  EXPECT_TRUE(fs::is_symlink(dir / "shot/new.json"));
}

std::string this_host_tag() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  std::string tag(name);
  for (char& c : tag)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return tag;
}

// Rule 4: the temporary file of a killed write is removed by the next write into its
// folder; those of live processes and of other machines are not.
TEST(AtomicFileTest, NextWriteRemovesTemporariesOfDeadProcessesOnly) {
  test::TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // its PID now names no process
  const std::string host = this_host_tag();
  const std::string dead = ".shot.mien-tmp-" + host + "-" + std::to_string(child) + "-3.exr";
  const std::string live = ".shot.mien-tmp-" + host + "-" + std::to_string(getppid()) + "-0.exr";
  const std::string elsewhere = ".shot.mien-tmp-otherhost-" + std::to_string(child) + "-0.exr";
  const std::string unrelated = ".shot.exr.swp";
  for (const std::string& name : {dead, live, elsewhere, unrelated})
    std::ofstream(dir / name) << "x";
  write_file_atomic((dir / "shot.json").string(), "{}");
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / elsewhere));
  EXPECT_TRUE(fs::exists(dir / unrelated));
  EXPECT_EQ(entries(dir.path()), 4u);
}

}  // namespace
}  // namespace mien
