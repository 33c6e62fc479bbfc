// The per-frame result cache (what the blend's and the interpolation's tiles share).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "mien/base/frame_cache.hpp"

namespace mien {
namespace {

TEST(FrameCache, EachKeyIsComputedOnceWhileItIsKept) {
  FrameCache<int> cache(2);
  int runs = 0;
  const auto compute = [&](int value) {
    return [&runs, value] {
      ++runs;
      return value;
    };
  };
  EXPECT_EQ(*cache.get("frame 1", compute(1)), 1);
  EXPECT_EQ(*cache.get("frame 1", compute(99)), 1);  // kept: not computed again
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(*cache.get("frame 2", compute(2)), 2);
  EXPECT_EQ(*cache.get("frame 3", compute(3)), 3);  // evicts frame 1, the oldest
  EXPECT_EQ(*cache.get("frame 1", compute(10)), 10);
  EXPECT_EQ(runs, 4);
  EXPECT_EQ(cache.computed(), 4);
}

TEST(FrameCache, ConcurrentTilesOfOneFrameGetOneResult) {
  FrameCache<std::vector<int>> cache(4);
  std::atomic<int> runs{0};
  std::vector<const std::vector<int>*> seen(8);
  std::vector<std::thread> tiles;
  for (int i = 0; i < 8; ++i)
    tiles.emplace_back([&, i] {
      const auto plan = cache.get("frame 7", [&] {
        ++runs;
        return std::vector<int>(1000, 7);
      });
      seen[static_cast<size_t>(i)] = plan.get();
      EXPECT_EQ((*plan)[999], 7);
    });
  for (std::thread& tile : tiles) tile.join();
  // Threads that raced may each have computed, but all but one result were dropped: every
  // later call gets the kept one.
  const auto kept = cache.get("frame 7", [&] { return std::vector<int>(); });
  EXPECT_EQ(kept->size(), 1000u);
  EXPECT_LE(runs.load(), 8);
  EXPECT_GE(runs.load(), 1);
}

}  // namespace
}  // namespace mien
