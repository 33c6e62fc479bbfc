#include "mien/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mien {

Raster rasterize(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles, int width,
                 int height) {
  Raster raster;
  raster.width = width;
  raster.height = height;
  const size_t pixels = static_cast<size_t>(width) * height;
  raster.triangle.assign(pixels, -1);
  raster.weights.assign(pixels, Eigen::Vector3f::Zero());
  raster.depth.assign(pixels, -std::numeric_limits<float>::infinity());

  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    const Eigen::Vector3d a = screen.col(triangles(0, t)), b = screen.col(triangles(1, t)),
                          c = screen.col(triangles(2, t));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;  // degenerate in projection: seen edge-on
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 =
        std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 =
        std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric weights from signed sub-areas; all of one sign inside.
        const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const double z = wa * a.z() + wb * b.z() + wc * c.z();
        const size_t index = static_cast<size_t>(y) * width + x;
        if (z <= raster.depth[index]) continue;
        raster.depth[index] = static_cast<float>(z);
        raster.triangle[index] = static_cast<int>(t);
        raster.weights[index] =
            Eigen::Vector3f(static_cast<float>(wa), static_cast<float>(wb), static_cast<float>(wc));
      }
    }
  }
  return raster;
}

}  // namespace mien
