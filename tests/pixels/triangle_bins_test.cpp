// Binned rasterisation (what a host's small tiles use): the same raster as testing every
// triangle, for any region, on meshes with the awkward triangles a projected face can have.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "mien/image/image_view.hpp"
#include "mien/pixels/rasterizer.hpp"
#include "mien/pixels/triangle_bins.hpp"

namespace mien {
namespace {

struct Mesh {
  Eigen::Matrix3Xd screen;
  Eigen::Matrix3Xi triangles;
};

// Small triangles over 120 × 90 px, some overlapping (depth decides), plus a triangle far off
// screen, one spanning the whole picture, an edge-on one and one with a NaN corner.
Mesh awkward_mesh() {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(10, 130), y(5, 95), step(-9, 9), depth(-5, 5);
  constexpr int kSmall = 300;
  Mesh mesh;
  mesh.screen.resize(3, 3 * kSmall + 12);
  mesh.triangles.resize(3, kSmall + 4);
  for (int t = 0; t < kSmall; ++t) {
    const double cx = x(random), cy = y(random);
    for (int c = 0; c < 3; ++c) {
      mesh.screen.col(3 * t + c) << cx + step(random), cy + step(random), depth(random);
      mesh.triangles(c, t) = 3 * t + c;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix<double, 3, 12> extra =
      (Eigen::Matrix<double, 12, 3>() << 1e7, 1e7, 0, 1e7 + 50, 1e7, 0, 1e7, 1e7 + 50,
       0,                                            // far away
       -500, -500, -9, 900, -400, -9, 100, 900, -9,  // over everything, behind
       20, 20, 1, 60, 60, 1, 40, 40, 1,              // edge-on (no area)
       30, 30, 9, nan, 40, 9, 35, 60, 9)             // not finite
          .finished()
          .transpose();
  mesh.screen.rightCols<12>() = extra;
  for (int t = 0; t < 4; ++t)
    for (int c = 0; c < 3; ++c) mesh.triangles(c, kSmall + t) = 3 * kSmall + 3 * t + c;
  return mesh;
}

void expect_same_raster(const Raster& a, const Raster& b, const Rect& region) {
  EXPECT_EQ(a.triangle, b.triangle)
      << region.x << "," << region.y << " " << region.width << "x" << region.height;
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.coverage, b.coverage);
  ASSERT_EQ(a.weights.size(), b.weights.size());
  for (size_t i = 0; i < a.weights.size(); ++i) EXPECT_EQ(a.weights[i], b.weights[i]) << i;
}

TEST(TriangleBins, AnyRegionRastersAsWithoutBins) {
  const Mesh mesh = awkward_mesh();
  const TriangleBins bins(mesh.screen, mesh.triangles, 8);
  RasterOptions plain, binned;
  plain.coverage = binned.coverage = true;
  binned.bins = &bins;
  std::vector<Rect> regions = {{0, 0, 140, 100}, {-50, -50, 300, 300}, {40, 30, 1, 1},
                               {63, 47, 3, 2},   {7, 7, 16, 16},       {100, 80, 64, 64},
                               {-20, -20, 5, 5}, {400, 400, 8, 8},     {0, 0, 0, 0}};
  std::mt19937 random(11);
  std::uniform_int_distribution<int> corner(-10, 140), size(1, 20);
  for (int i = 0; i < 200; ++i)
    regions.push_back({corner(random), corner(random), size(random), size(random)});
  for (const Rect& region : regions)
    expect_same_raster(rasterize(mesh.screen, mesh.triangles, region, binned),
                       rasterize(mesh.screen, mesh.triangles, region, plain), region);
}

TEST(TriangleBins, NearListsEveryTriangleThatReachesTheRegionInOrder) {
  const Mesh mesh = awkward_mesh();
  const TriangleBins bins(mesh.screen, mesh.triangles, 8);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> corner(-10, 140), size(1, 12);
  for (int i = 0; i < 300; ++i) {
    const Rect region{corner(random), corner(random), size(random), size(random)};
    std::vector<int> near;
    ASSERT_TRUE(bins.near(region, near)) << "a small region gathers";
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
    EXPECT_EQ(std::adjacent_find(near.begin(), near.end()), near.end()) << "each once";
    for (int t = 0; t < mesh.triangles.cols(); ++t) {
      double lx = 1e300, hx = -1e300, ly = 1e300, hy = -1e300;
      bool finite = true;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d p = mesh.screen.col(mesh.triangles(c, t));
        finite = finite && p.allFinite();
        lx = std::min(lx, p.x()), hx = std::max(hx, p.x()), ly = std::min(ly, p.y()),
        hy = std::max(hy, p.y());
      }
      const bool reaches =
          !finite || (std::ceil(hx) >= region.x - 1 && std::floor(lx) <= region.x + region.width &&
                      std::ceil(hy) >= region.y - 1 && std::floor(ly) <= region.y + region.height);
      if (reaches) {
        EXPECT_TRUE(std::binary_search(near.begin(), near.end(), t)) << "triangle " << t;
      }
    }
  }
  std::vector<int> untouched = {42};
  EXPECT_FALSE(bins.near({-1000, -1000, 3000, 3000}, untouched))
      << "all of it: test every triangle";
  EXPECT_EQ(untouched, std::vector<int>{42});
}

TEST(TriangleBins, NoPixelOutsideTheReachIsCovered) {
  const Mesh mesh = awkward_mesh();
  EXPECT_FALSE(TriangleBins(mesh.screen, mesh.triangles).reach())
      << "a NaN corner reaches anywhere";
  const Eigen::Matrix3Xi finite = mesh.triangles.leftCols(300);  // the small triangles
  const std::optional<Rect> reach = TriangleBins(mesh.screen, finite).reach();
  ASSERT_TRUE(reach);
  RasterOptions options;
  options.coverage = true;
  const Rect area{-10, -10, 170, 130};  // all of them, and a margin
  const Raster raster = rasterize(mesh.screen, finite, area, options);
  int covered = 0;
  for (int y = 0; y < area.height; ++y)
    for (int x = 0; x < area.width; ++x)
      if (raster.covered(x, y) || raster.coverage_fraction(x, y) > 0) {
        ++covered;
        EXPECT_TRUE(contains(*reach, Rect{area.x + x, area.y + y, 1, 1})) << x << "," << y;
      }
  EXPECT_GT(covered, 1000);
  EXPECT_LT(reach->width, 160) << "the triangles' box, not the picture's";
  EXPECT_EQ(TriangleBins(mesh.screen, mesh.triangles.leftCols(0)).reach(), Rect({0, 0, 0, 0}));
}

TEST(TriangleBins, BinsForAnotherMeshAreRefused) {
  const Mesh mesh = awkward_mesh();
  const TriangleBins bins(mesh.screen, mesh.triangles.leftCols(10));
  RasterOptions options;
  options.bins = &bins;
  EXPECT_ANY_THROW(rasterize(mesh.screen, mesh.triangles, Rect{0, 0, 8, 8}, options));
}

}  // namespace
}  // namespace mien
