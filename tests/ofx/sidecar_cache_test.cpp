// The sidecar cache of plugins/support: loads once per (path, content), reloads on a change,
// shares one load between concurrent renders, and names the file it cannot read.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <vector>

#include "mien/ofx/sidecar_cache.hpp"
#include "test_support.hpp"

namespace mien::test {
namespace {

using mien::ofx::SidecarCache;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SidecarCache, LoadsOncePerContent) {
  TempDir dir;
  const std::string path = (dir / "shot.fit.json").string();
  std::ofstream(path) << "first";
  SidecarCache<std::string> cache(read_text);
  EXPECT_EQ(*cache.get(path), "first");
  EXPECT_EQ(*cache.get(path), "first");
  EXPECT_EQ(cache.loads(), 1);
  // Same bytes written again (a new modification time): the checksum says unchanged.
  std::ofstream(path) << "first";
  EXPECT_EQ(*cache.get(path), "first");
  EXPECT_EQ(cache.loads(), 1);
  // New content, even of the same size: loaded again.
  std::ofstream(path) << "other";
  EXPECT_EQ(*cache.get(path), "other");
  EXPECT_EQ(cache.loads(), 2);
  // Another path: loaded again.
  const std::string second = (dir / "b.json").string();
  std::ofstream(second) << "second";
  EXPECT_EQ(*cache.get(second), "second");
  EXPECT_EQ(cache.loads(), 3);
}

TEST(SidecarCache, ConcurrentRendersShareOneLoad) {
  TempDir dir;
  const std::string path = (dir / "s.json").string();
  std::ofstream(path) << "shared";
  std::atomic<int> calls{0};
  SidecarCache<std::string> cache([&](const std::string& p) {
    ++calls;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return read_text(p);
  });
  std::vector<std::thread> threads;
  std::vector<std::shared_ptr<const std::string>> seen(8);
  for (int i = 0; i < 8; ++i) threads.emplace_back([&, i] { seen[i] = cache.get(path); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(calls.load(), 1);
  for (const auto& s : seen) EXPECT_EQ(s.get(), seen[0].get());
}

TEST(SidecarCache, AMissingFileIsAnErrorNamingIt) {
  TempDir dir;
  const std::string path = (dir / "missing.json").string();
  SidecarCache<std::string> cache(read_text);
  try {
    cache.get(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.context().file, path);
  }
}

}  // namespace
}  // namespace mien::test
