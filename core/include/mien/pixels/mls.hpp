// Moving Least Squares deformation (Schaefer, McPhail, Warren, "Image Deformation Using
// Moving Least Squares", SIGGRAPH 2006): a smooth map of the plane that carries control
// points p_i to q_i, with at every point v the best affine, similarity or rigid transform
// of the controls weighted by w_i = 1 / |p_i − v|^(2a) (a = 1).
//
// The boundary blend uses it to spread the disagreement between the face flow and the
// background flow, known along the face's outline, smoothly over the area around the face.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "mien/base/row_bands.hpp"
#include "mien/image/image.hpp"

namespace mien {

enum class MlsVariant { affine, similarity, rigid };

// "affine", "similarity", "rigid"; the parser throws mien::Error on any other name.
const char* mls_variant_name(MlsVariant variant);
MlsVariant parse_mls_variant(const std::string& name);

// f(v) for controls p (2 × n) -> q (2 × n). f(p_i) = q_i exactly; the affine variant
// reproduces any affine map of the controls everywhere, similarity any similarity, rigid
// any rigid motion. Needs at least one control (three not on a line for affine).
Eigen::Vector2d mls_deform(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& q,
                           const Eigen::Vector2d& v, MlsVariant variant);

// The displacement f(v) − v evaluated exactly at the corners of a grid of `step` pixels
// over `region` (pixel centres x + 0.5), and bilinearly between them: exact MLS costs
// O(controls) per point, which at 1080p would take seconds for every pixel.
class MlsField {
 public:
  // `needed(x, y)`, when given, says which grid corners are ever read; the others are left
  // at 0 displacement without evaluating MLS (the blend reads the field only near the face).
  // The grid's rows are evaluated in `bands` (`needed` is called from each band's thread).
  MlsField(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& q, MlsVariant variant,
           const Rect& region, int step,
           const std::function<bool(double x, double y)>& needed = nullptr,
           const RowBands& bands = {});
  // At a point in image coordinates inside the region (clamped to it outside).
  Eigen::Vector2d displacement(double x, double y) const;

 private:
  Rect region_;
  int step_ = 1;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<Eigen::Vector2d> grid_;  // row-major, (columns_ × rows_)
};

}  // namespace mien
