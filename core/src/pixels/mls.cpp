#include "mien/pixels/mls.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"

namespace mien {

const char* mls_variant_name(MlsVariant variant) {
  switch (variant) {
    case MlsVariant::affine: return "affine";
    case MlsVariant::similarity: return "similarity";
    case MlsVariant::rigid: return "rigid";
  }
  return "?";
}

MlsVariant parse_mls_variant(const std::string& name) {
  for (const MlsVariant variant : {MlsVariant::affine, MlsVariant::similarity, MlsVariant::rigid})
    if (name == mls_variant_name(variant)) return variant;
  throw Error({}, "unknown MLS variant '" + name + "' (affine, similarity or rigid)");
}

Eigen::Vector2d mls_deform(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& q,
                           const Eigen::Vector2d& v, MlsVariant variant) {
  const Eigen::Index n = p.cols();
  if (n == 0 || q.cols() != n) throw Error({}, "MLS: needs matching, non-empty control points");
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d2 = (p.col(i) - v).squaredNorm();
    if (d2 < 1e-20) return q.col(i);  // on a control point: the weight is infinite
    w(i) = 1.0 / d2;
  }
  const double weight_sum = w.sum();
  const Eigen::Vector2d p_star = p * w / weight_sum, q_star = q * w / weight_sum;
  const Eigen::Matrix2Xd p_hat = p.colwise() - p_star, q_hat = q.colwise() - q_star;
  const Eigen::Vector2d from = v - p_star;

  if (variant == MlsVariant::affine) {
    // M = (Σ w p̂ p̂ᵀ)⁻¹ Σ w p̂ q̂ᵀ; f(v) = Mᵀ (v − p*) + q*.
    const Eigen::Matrix2d pp = p_hat * w.asDiagonal() * p_hat.transpose();
    const Eigen::Matrix2d pq = p_hat * w.asDiagonal() * q_hat.transpose();
    const Eigen::Matrix2d m = pp.ldlt().solve(pq);
    return m.transpose() * from + q_star;
  }
  // Similarity and rigid as complex numbers: the best a in Σ w |a p̂ − q̂|² is
  // a = Σ w conj(p̂) q̂ / Σ w |p̂|²; rigid keeps only its angle (Schaefer et al., §2.2-2.3).
  double re = 0, im = 0, norm = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double px = p_hat(0, i), py = p_hat(1, i), qx = q_hat(0, i), qy = q_hat(1, i);
    re += w(i) * (px * qx + py * qy);
    im += w(i) * (px * qy - py * qx);
    norm += w(i) * (px * px + py * py);
  }
  double scale;
  if (variant == MlsVariant::rigid) {
    scale = std::hypot(re, im);
    if (!(scale > 0)) return from + q_star;  // every control at p*: a pure translation
  } else {
    scale = norm;
    if (!(scale > 0)) return from + q_star;
  }
  const double a = re / scale, b = im / scale;
  return Eigen::Vector2d(a * from.x() - b * from.y(), b * from.x() + a * from.y()) + q_star;
}

MlsField::MlsField(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& q, MlsVariant variant,
                   const Rect& region, int step,
                   const std::function<bool(double x, double y)>& needed, const RowBands& bands)
    : region_(region), step_(std::max(1, step)) {
  columns_ = std::max(1, region.width) / step_ + 2;
  rows_ = std::max(1, region.height) / step_ + 2;
  grid_.resize(static_cast<size_t>(columns_) * rows_);
  run_in_row_bands(bands, 0, rows_, [&](int first_row, int end_row) {
    for (int r = first_row; r < end_row; ++r)
      for (int c = 0; c < columns_; ++c) {
        const Eigen::Vector2d v(region.x + c * step_ + 0.5, region.y + r * step_ + 0.5);
        grid_[static_cast<size_t>(r) * columns_ + c] =
            !needed || needed(v.x(), v.y()) ? Eigen::Vector2d(mls_deform(p, q, v, variant) - v)
                                            : Eigen::Vector2d::Zero();
      }
  });
}

Eigen::Vector2d MlsField::displacement(double x, double y) const {
  const double gx = std::clamp((x - 0.5 - region_.x) / step_, 0.0, columns_ - 1.0);
  const double gy = std::clamp((y - 0.5 - region_.y) / step_, 0.0, rows_ - 1.0);
  const int c0 = std::min(static_cast<int>(gx), columns_ - 2 < 0 ? 0 : columns_ - 2);
  const int r0 = std::min(static_cast<int>(gy), rows_ - 2 < 0 ? 0 : rows_ - 2);
  const int c1 = std::min(c0 + 1, columns_ - 1), r1 = std::min(r0 + 1, rows_ - 1);
  const double fx = gx - c0, fy = gy - r0;
  const auto at = [&](int r, int c) { return grid_[static_cast<size_t>(r) * columns_ + c]; };
  return (1 - fy) * ((1 - fx) * at(r0, c0) + fx * at(r0, c1)) +
         fy * ((1 - fx) * at(r1, c0) + fx * at(r1, c1));
}

}  // namespace mien
