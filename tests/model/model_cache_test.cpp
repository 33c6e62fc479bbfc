// The process-wide model cache (mien/model/model_cache.hpp): one read per unchanged file, a
// new read when the file is replaced or rewritten, one read for concurrent callers, and the
// last model asked for kept after its users let it go.
#include "mien/model/model_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>
#include <vector>

#include "mien/base/error.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

// A private copy of the small test model, so the test may replace it.
fs::path copy_model(const test::TempDir& dir, const std::string& name) {
  const fs::path path = dir / name;
  fs::copy_file(test::model_path("additive50"), path);
  return path;
}

TEST(ModelCacheTest, AnUnchangedFileIsReadOnceAndSharedWhereverItIsNamedFrom) {
  test::TempDir dir;
  const fs::path path = copy_model(dir, "a.mienmodel");
  const int reads = shared_face_model_reads();
  const auto first = shared_face_model(path.string());
  const auto again = shared_face_model((dir.path() / "." / "a.mienmodel").string());
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(shared_face_model_reads(), reads + 1);
  EXPECT_GT(first->vertex_count(), 0);
}

TEST(ModelCacheTest, AReplacedOrRewrittenFileIsReadAgain) {
  test::TempDir dir;
  const fs::path path = copy_model(dir, "b.mienmodel");
  const auto first = shared_face_model(path.string());
  const int reads = shared_face_model_reads();

  // Replaced as atomic writers do: another file renamed over it (a new inode).
  fs::copy_file(test::model_path("additive50"), dir / "new.mienmodel");
  fs::rename(dir / "new.mienmodel", path);
  const auto replaced = shared_face_model(path.string());
  EXPECT_NE(first.get(), replaced.get());
  EXPECT_EQ(shared_face_model_reads(), reads + 1);

  // Rewritten in place: the same inode, a later modification time.
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(2));
  const auto rewritten = shared_face_model(path.string());
  EXPECT_NE(replaced.get(), rewritten.get());
  EXPECT_EQ(shared_face_model_reads(), reads + 2);
}

TEST(ModelCacheTest, ConcurrentCallersWaitForOneRead) {
  test::TempDir dir;
  const fs::path path = copy_model(dir, "c.mienmodel");
  const int reads = shared_face_model_reads();
  std::vector<std::shared_ptr<const FaceModel>> models(4);
  std::vector<std::thread> threads;
  for (auto& model : models)
    threads.emplace_back([&model, &path] { model = shared_face_model(path.string()); });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(shared_face_model_reads(), reads + 1);
  for (const auto& model : models) EXPECT_EQ(model.get(), models[0].get());
}

TEST(ModelCacheTest, TheLastModelAskedForOutlivesItsUsers) {
  test::TempDir dir;
  const fs::path path = copy_model(dir, "d.mienmodel");
  const FaceModel* address = shared_face_model(path.string()).get();  // released at once
  const int reads = shared_face_model_reads();
  EXPECT_EQ(shared_face_model(path.string()).get(), address);
  EXPECT_EQ(shared_face_model_reads(), reads);

  // Another model asked for in between: the first is freed with its last user, read again.
  const fs::path other = copy_model(dir, "e.mienmodel");
  shared_face_model(other.string());
  shared_face_model(path.string());
  EXPECT_EQ(shared_face_model_reads(), reads + 2);
}

TEST(ModelCacheTest, AMissingOrDamagedFileIsRefusedNamingIt) {
  test::TempDir dir;
  const fs::path missing = dir / "missing.mienmodel";
  try {
    shared_face_model(missing.string());
    FAIL() << "a missing model was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(missing.string()), std::string::npos) << error.what();
  }
  const fs::path damaged = copy_model(dir, "damaged.mienmodel");
  fs::resize_file(damaged, fs::file_size(damaged) / 2);
  EXPECT_THROW(shared_face_model(damaged.string()), Error);
}

}  // namespace
}  // namespace mien
