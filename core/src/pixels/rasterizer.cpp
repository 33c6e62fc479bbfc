#include "mien/pixels/rasterizer.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>

#include "mien/base/error.hpp"

namespace mien {

namespace {

// Calls `draw(t)` for every triangle that may reach `region`, in ascending order (the
// z-buffer keeps the first of equally near triangles, so the order is part of the result).
template <typename Draw>
void for_each_candidate(const Eigen::Matrix3Xi& triangles, const Rect& region,
                        const TriangleBins* bins, const Draw& draw) {
  std::vector<int> near;
  if (bins && bins->near(region, near)) {
    for (const int t : near) draw(t);
  } else {
    for (Eigen::Index t = 0; t < triangles.cols(); ++t) draw(static_cast<int>(t));
  }
}

// The sub-sample coverage of Raster::coverage. A pixel whose centre and whose 8 neighbours'
// centres are all covered counts as wholly covered, one whose 3 × 3 centres are all
// uncovered as not at all; only the pixels in between (the silhouette) are tested at
// 4 × 4 sub-samples, which keeps the cost near that of the centres alone. The region's own
// border pixels count as silhouette, so a pixel's coverage depends only on its neighbours,
// never on where the region ends.
void add_coverage(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles,
                  const TriangleBins* bins, Raster& raster) {
  const int w = raster.width, h = raster.height;
  std::vector<unsigned char> silhouette(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t index = static_cast<size_t>(y) * w + x;
      const bool centre = raster.triangle[index] >= 0;
      bool mixed = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      for (int dy = -1; dy <= 1 && !mixed; ++dy)
        for (int dx = -1; dx <= 1 && !mixed; ++dx)
          mixed = (raster.triangle[static_cast<size_t>(y + dy) * w + x + dx] >= 0) != centre;
      silhouette[index] = mixed;
      raster.coverage[index] = mixed ? 0 : (centre ? 0xffff : 0);
    }
  const Rect& region = raster.region;
  for_each_candidate(triangles, region, bins, [&](int t) {
    const Eigen::Vector3d a = screen.col(triangles(0, t)), b = screen.col(triangles(1, t)),
                          c = screen.col(triangles(2, t));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (!(std::abs(area) >= 1e-12)) return;
    const int x0 = std::max(region.x, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(region.x + w - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(region.y, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(region.y + h - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t index = static_cast<size_t>(y - region.y) * w + (x - region.x);
        if (!silhouette[index] || raster.coverage[index] == 0xffff) continue;
        std::uint16_t mask = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const double px = x + 0.125 + 0.25 * sx, py = y + 0.125 + 0.25 * sy;
            const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
            const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
            if (wa >= 0 && wb >= 0 && 1.0 - wa - wb >= 0)
              mask |= static_cast<std::uint16_t>(1u << (4 * sy + sx));
          }
        raster.coverage[index] |= mask;
      }
  });
}

}  // namespace

float Raster::coverage_fraction(int x, int y) const {
  if (coverage.empty()) return covered(x, y) ? 1.0f : 0.0f;
  return static_cast<float>(std::bitset<16>(coverage[static_cast<size_t>(y) * width + x]).count()) /
         16.0f;
}

Raster rasterize(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles,
                 const Rect& region, const RasterOptions& options) {
  Raster raster;
  raster.region = region;
  raster.width = std::max(0, region.width);
  raster.height = std::max(0, region.height);
  const size_t pixels = static_cast<size_t>(raster.width) * raster.height;
  raster.triangle.assign(pixels, -1);
  raster.weights.assign(pixels, Eigen::Vector3f::Zero());
  raster.depth.assign(pixels, -std::numeric_limits<float>::infinity());
  if (options.coverage) raster.coverage.assign(pixels, 0);
  if (pixels == 0) return raster;
  const int region_x1 = region.x + raster.width - 1, region_y1 = region.y + raster.height - 1;

  if (options.bins && options.bins->triangle_count() != triangles.cols())
    throw Error({}, "rasterize: the triangle bins were made for another mesh");
  for_each_candidate(triangles, region, options.bins, [&](int t) {
    const Eigen::Vector3d a = screen.col(triangles(0, t)), b = screen.col(triangles(1, t)),
                          c = screen.col(triangles(2, t));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (!(std::abs(area) >= 1e-12)) return;  // seen edge-on, or not finite
    const double lowest_x = std::min({a.x(), b.x(), c.x()}), highest_x = std::max({a.x(), b.x(), c.x()});
    const double lowest_y = std::min({a.y(), b.y(), c.y()}), highest_y = std::max({a.y(), b.y(), c.y()});
    if (highest_x < region.x || lowest_x > region_x1 + 1.0 || highest_y < region.y ||
        lowest_y > region_y1 + 1.0)
      return;
    const int x0 = std::max(region.x, static_cast<int>(std::floor(lowest_x)));
    const int x1 = std::min(region_x1, static_cast<int>(std::ceil(highest_x)));
    const int y0 = std::max(region.y, static_cast<int>(std::floor(lowest_y)));
    const int y1 = std::min(region_y1, static_cast<int>(std::ceil(highest_y)));
    // Barycentric weights from signed sub-areas; all of one sign inside.
    const auto weights_at = [&](double px, double py, double& wa, double& wb, double& wc) {
      wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
      wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
      wc = 1.0 - wa - wb;
      return wa >= 0 && wb >= 0 && wc >= 0;
    };
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const size_t index = static_cast<size_t>(y - region.y) * raster.width + (x - region.x);
        double wa, wb, wc;
        if (!weights_at(x + 0.5, y + 0.5, wa, wb, wc)) continue;
        const double z = wa * a.z() + wb * b.z() + wc * c.z();
        if (z <= raster.depth[index]) continue;
        raster.depth[index] = static_cast<float>(z);
        raster.triangle[index] = static_cast<int>(t);
        raster.weights[index] =
            Eigen::Vector3f(static_cast<float>(wa), static_cast<float>(wb), static_cast<float>(wc));
      }
    }
  });
  if (options.coverage) add_coverage(screen, triangles, options.bins, raster);
  return raster;
}

}  // namespace mien
