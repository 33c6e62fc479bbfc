// Triangles of a projected mesh binned by where they fall on screen, so that a small region
// (a host's tile) rasterises only the triangles that can reach it instead of testing all of
// them. Made once per frame; the rasteriser asks it for each region (RasterOptions::bins).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "mien/image/image.hpp"

namespace mien {

class TriangleBins {
 public:
  // Bins `triangles` (columns of vertex indices into `screen`, whose rows are x, y in pixels)
  // on a grid of square cells of `cell_px` pixels (more for a mesh spread very wide) over
  // where nearly all of them lie.
  TriangleBins(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles, int cell_px = 16);

  // Writes to `out`, in ascending order and once each, every triangle whose bounding box
  // (rounded out to whole pixels) reaches `region` grown by one pixel, and perhaps a few
  // more; that is every triangle the rasteriser draws any pixel or sub-sample of `region`
  // from. Returns false, leaving `out` as it is, when the region covers so much of the mesh
  // that testing every triangle costs less than gathering them.
  bool near(const Rect& region, std::vector<int>& out) const;

  int triangle_count() const { return triangle_count_; }

  // The pixels any triangle can cover a sub-sample of (the union of their boxes, rounded out
  // to whole pixels); none can reach a pixel outside it. Empty for no triangles; nothing
  // when a triangle has a corner that is not finite (it may reach anywhere).
  std::optional<Rect> reach() const;

 private:
  // The cell of a pixel column (row); one beyond the grid falls in its edge cell (division
  // truncates toward zero, and the clamp puts anything before the grid in its first cell).
  int cell_column(long long x) const;
  int cell_row(long long y) const;

  int triangle_count_ = 0;
  int cell_px_ = 16;
  std::optional<Rect> reach_ = Rect{0, 0, 0, 0};
  Rect grid_;  // the cells' area in pixels: columns_ × rows_ cells of cell_px_
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<int>> cells_;  // triangles per cell, ascending
  std::vector<int> anywhere_;  // triangles with a corner that is not finite: tested always
};

}  // namespace mien
