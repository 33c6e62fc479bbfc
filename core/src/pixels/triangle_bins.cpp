#include "mien/pixels/triangle_bins.hpp"

#include <algorithm>
#include <cmath>

namespace mien {
namespace {

// Far beyond any frame, well inside an int: a face projected to 1e9 px still bins.
constexpr double kFarthest = 1 << 29;
// Cells per side at most, so that a mesh spread over a huge area does not make a huge grid.
constexpr int kMaxCellsPerSide = 512;
// A cell as asked at most (the grid's width in pixels must stay an int).
constexpr int kMaxCellPx = 1 << 16;

int pixel_floor(double v) {
  return static_cast<int>(std::floor(std::clamp(v, -kFarthest, kFarthest)));
}
int pixel_ceil(double v) {
  return static_cast<int>(std::ceil(std::clamp(v, -kFarthest, kFarthest)));
}

struct PixelBox {
  int x0, y0, x1, y1;  // inclusive
};

}  // namespace

TriangleBins::TriangleBins(const Eigen::Matrix3Xd& screen, const Eigen::Matrix3Xi& triangles,
                           int cell_px)
    : triangle_count_(static_cast<int>(triangles.cols())) {
  std::vector<PixelBox> boxes(static_cast<size_t>(triangle_count_));
  std::vector<bool> finite(boxes.size());
  std::vector<int> centre_x, centre_y;
  for (int t = 0; t < triangle_count_; ++t) {
    double lx = screen(0, triangles(0, t)), hx = lx, ly = screen(1, triangles(0, t)), hy = ly;
    bool ok = std::isfinite(lx) && std::isfinite(ly);
    for (int c = 1; c < 3; ++c) {
      const double x = screen(0, triangles(c, t)), y = screen(1, triangles(c, t));
      ok = ok && std::isfinite(x) && std::isfinite(y);
      lx = std::min(lx, x), hx = std::max(hx, x), ly = std::min(ly, y), hy = std::max(hy, y);
    }
    finite[static_cast<size_t>(t)] = ok;
    if (!ok) {
      anywhere_.push_back(t);
      continue;
    }
    const PixelBox box{pixel_floor(lx), pixel_floor(ly), pixel_ceil(hx), pixel_ceil(hy)};
    boxes[static_cast<size_t>(t)] = box;
    centre_x.push_back(box.x0 / 2 + box.x1 / 2);
    centre_y.push_back(box.y0 / 2 + box.y1 / 2);
  }
  if (!anywhere_.empty()) {
    reach_.reset();
  } else if (!centre_x.empty()) {
    PixelBox all = boxes.front();
    for (const PixelBox& box : boxes)
      all = {std::min(all.x0, box.x0), std::min(all.y0, box.y0), std::max(all.x1, box.x1),
             std::max(all.y1, box.y1)};
    reach_ = Rect{all.x0, all.y0, all.x1 - all.x0 + 1, all.y1 - all.y0 + 1};
  }
  if (centre_x.empty()) return;
  // The grid spans where nearly all triangles are (2nd to 98th percentile of their centres),
  // so one stray triangle far off does not spread the cells thin. Boxes and regions beyond it
  // are clamped to its edge cells, which keeps every triangle that reaches a region listed.
  const auto percentile = [](std::vector<int>& values, double share) {
    const auto at =
        values.begin() + static_cast<long>(share * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    return *at;
  };
  const int x0 = percentile(centre_x, 0.02), x1 = percentile(centre_x, 0.98);
  const int y0 = percentile(centre_y, 0.02), y1 = percentile(centre_y, 0.98);
  const long long width = static_cast<long long>(x1) - x0 + 1,
                  height = static_cast<long long>(y1) - y0 + 1;
  const long long widest = std::max(width, height);
  cell_px_ = static_cast<int>(std::max<long long>(
      std::clamp(cell_px, 1, kMaxCellPx), (widest + kMaxCellsPerSide - 1) / kMaxCellsPerSide));
  columns_ = static_cast<int>((width + cell_px_ - 1) / cell_px_);
  rows_ = static_cast<int>((height + cell_px_ - 1) / cell_px_);
  grid_ = Rect{x0, y0, columns_ * cell_px_, rows_ * cell_px_};
  cells_.resize(static_cast<size_t>(columns_) * rows_);
  for (int t = 0; t < triangle_count_; ++t) {
    if (!finite[static_cast<size_t>(t)]) continue;
    const PixelBox& box = boxes[static_cast<size_t>(t)];
    for (int cy = cell_row(box.y0); cy <= cell_row(box.y1); ++cy)
      for (int cx = cell_column(box.x0); cx <= cell_column(box.x1); ++cx)
        cells_[static_cast<size_t>(cy) * columns_ + cx].push_back(t);
  }
}

std::optional<Rect> TriangleBins::reach() const { return reach_; }

int TriangleBins::cell_column(long long x) const {
  return static_cast<int>(std::clamp<long long>((x - grid_.x) / cell_px_, 0, columns_ - 1));
}

int TriangleBins::cell_row(long long y) const {
  return static_cast<int>(std::clamp<long long>((y - grid_.y) / cell_px_, 0, rows_ - 1));
}

bool TriangleBins::near(const Rect& region, std::vector<int>& out) const {
  if (cells_.empty()) {  // no triangle with finite corners
    out = anywhere_;
    return true;
  }
  // Grown by one pixel: the rasteriser draws a triangle whose box ends within a pixel of the
  // region (its sub-samples and pixel centres lie up to a pixel inside the region's edges).
  const long long x0 = static_cast<long long>(region.x) - 1,
                  y0 = static_cast<long long>(region.y) - 1;
  const long long x1 = static_cast<long long>(region.x) + region.width;
  const long long y1 = static_cast<long long>(region.y) + region.height;
  const int cx0 = cell_column(x0), cx1 = cell_column(x1), cy0 = cell_row(y0), cy1 = cell_row(y1);
  const long long cells = static_cast<long long>(cx1 - cx0 + 1) * (cy1 - cy0 + 1);
  // A region over a quarter of the grid: gathering and sorting would cost more than testing.
  if (cells * 4 > static_cast<long long>(cells_.size())) return false;
  out = anywhere_;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      const std::vector<int>& cell = cells_[static_cast<size_t>(cy) * columns_ + cx];
      out.insert(out.end(), cell.begin(), cell.end());
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return true;
}

}  // namespace mien
