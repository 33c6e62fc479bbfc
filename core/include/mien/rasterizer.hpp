// Z-buffered rasterisation of a projected triangle mesh: for each pixel, the front-most
// triangle covering its centre and the barycentric coordinates there. The expression flow
// (Eq. 24) interpolates per-vertex flow with it, and the matte is its coverage; the model
// figures are shaded from it.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mien {

struct Raster {
  int width = 0;
  int height = 0;
  std::vector<int> triangle;             // per pixel, row-major; -1 where no triangle covers it
  std::vector<Eigen::Vector3f> weights;  // per pixel, barycentric weights of the triangle's corners
  std::vector<float> depth;              // per pixel, interpolated depth (larger is nearer)

  bool covered(int x, int y) const { return triangle[static_cast<size_t>(y) * width + x] >= 0; }
};

// `screen` holds per vertex (x, y) in pixels (y down, pixel centres at +0.5) and a depth
// that grows toward the viewer. Triangles are drawn from both sides.
Raster rasterize(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles, int width,
                 int height);

}  // namespace mien
