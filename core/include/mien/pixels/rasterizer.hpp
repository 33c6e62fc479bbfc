// Z-buffered rasterisation of a projected triangle mesh: for each pixel, the front-most
// triangle covering its centre and the barycentric coordinates there. The expression flow
// (Eq. 24) interpolates per-vertex positions with it, and its matte is the coverage; the
// model figures are shaded from it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mien/image/image.hpp"
#include "mien/pixels/triangle_bins.hpp"

namespace mien {

struct Raster {
  Rect region;  // the pixels rasterised, in the screen's pixel coordinates
  int width = 0;   // region.width
  int height = 0;  // region.height
  // Per pixel of the region, row-major, indexed relative to the region's corner:
  std::vector<int> triangle;             // front-most triangle covering the centre, or -1
  std::vector<Eigen::Vector3f> weights;  // barycentric weights of that triangle's corners
  std::vector<float> depth;              // interpolated depth (larger is nearer)
  // With RasterOptions::coverage: which of the pixel's 4 × 4 sub-sample points any triangle
  // covers (bit 4·row + column), whatever its depth, tested along the silhouette only: a
  // pixel whose 3 × 3 neighbourhood of centres is all covered (all uncovered) counts as
  // wholly covered (uncovered). Empty without the option.
  std::vector<std::uint16_t> coverage;

  bool covered(int x, int y) const { return triangle[static_cast<size_t>(y) * width + x] >= 0; }
  // Covered share of pixel (x, y), 0 to 1, from the sub-samples.
  float coverage_fraction(int x, int y) const;
};

struct RasterOptions {
  bool coverage = false;  // also record the 4 × 4 sub-sample coverage (anti-aliased mattes)
  // The same triangles binned from the same screen positions (only the triangle count is
  // checked): only those near the region are tested. The raster is the same with or without;
  // with, a small region costs little.
  const TriangleBins* bins = nullptr;
};

// `screen` holds per vertex (x, y) in pixels (y down, pixel centres at +0.5) and a depth
// that grows toward the viewer. Triangles are drawn from both sides. Only the pixels of
// `region` are computed, each pixel's triangle, weights and depth exactly as in a raster of a
// larger region; its coverage too, except on the region's own border, where every pixel is
// tested at its sub-samples (so a caller that needs tiles to agree, as the flow does, keeps a
// margin of a pixel or more around what it uses).
Raster rasterize(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles,
                 const Rect& region, const RasterOptions& options = {});

// The whole picture [0, width) × [0, height).
inline Raster rasterize(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles,
                        int width, int height) {
  return rasterize(screen, triangles, Rect{0, 0, width, height});
}

}  // namespace mien
