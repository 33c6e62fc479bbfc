#include "fit_review.hpp"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <limits>

#include "mien/pose.hpp"

namespace mien::cli {
namespace {

// iBUG-68 jaw points (0-based): 0-7 follow the subject's right chain, 9-16 the left one;
// 8, the chin, keeps its fixed vertex.
constexpr int kJawPoints = 17, kChin = 8;

// Sub-pixel drawing: OpenCV's `shift` keeps 4 fractional bits.
constexpr int kShift = 4;
cv::Point fixed_point(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * (1 << kShift))),
          static_cast<int>(std::lround(p.y() * (1 << kShift)))};
}

}  // namespace

void draw_fit_review(cv::Mat& canvas, const Rect& region, int zoom, const FaceModel& model,
                     const FitSidecar& fit, const FitFrame& frame, const LandmarkFrame* tracked) {
  const Eigen::Matrix3Xd shape = model.shape(frame.beta, fit.gamma);
  const Eigen::Matrix2Xd image = project(frame.pose, shape);
  // Image coordinates -> canvas pixels (pixel centres at + 0.5, so no half-pixel shift).
  const auto at = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    return {(p.x() - region.x) * zoom - 0.5, (p.y() - region.y) * zoom - 0.5};
  };

  // The mesh: edges of triangles facing the camera (rotated normal toward +z), drawn over a
  // copy and blended, so the footage shows through.
  const Eigen::Matrix3d rotation = rotation_matrix(frame.pose);
  cv::Mat mesh = canvas.clone();
  const Eigen::Matrix3Xi& triangles = model.triangles();
  for (Eigen::Index k = 0; k < triangles.cols(); ++k) {
    const Eigen::Vector3d a = shape.col(triangles(0, k)), b = shape.col(triangles(1, k)),
                          c = shape.col(triangles(2, k));
    if ((rotation * (b - a).cross(c - a)).z() <= 0) continue;
    for (int e = 0; e < 3; ++e)
      cv::line(mesh, fixed_point(at(image.col(triangles(e, k)))),
               fixed_point(at(image.col(triangles((e + 1) % 3, k)))), {200, 200, 200}, 1,
               cv::LINE_AA, kShift);
  }
  cv::addWeighted(mesh, 0.3, canvas, 0.7, 0, canvas);

  const std::vector<int>& landmarks = model.landmarks_ibug68();
  const bool has_points =
      tracked && tracked->points.cols() == static_cast<Eigen::Index>(landmarks.size());
  const int radius = std::max(2, zoom + 1);
  for (size_t k = 0; k < landmarks.size(); ++k) {
    Eigen::Vector2d fitted = image.col(landmarks[k]);
    bool contour = false;
    if (has_points && static_cast<int>(k) < kJawPoints && static_cast<int>(k) != kChin) {
      // The contour match: the chain vertex nearest the tracked point.
      const std::vector<int>& chain =
          static_cast<int>(k) < kChin ? model.contour_right() : model.contour_left();
      double best = std::numeric_limits<double>::infinity();
      for (const int v : chain) {
        const double d =
            (image.col(v) - tracked->points.col(static_cast<Eigen::Index>(k))).squaredNorm();
        if (d < best) best = d, fitted = image.col(v);
      }
      contour = !chain.empty();
    }
    if (has_points)
      cv::line(canvas, fixed_point(at(fitted)),
               fixed_point(at(tracked->points.col(static_cast<Eigen::Index>(k)))), {40, 40, 230}, 2,
               cv::LINE_AA, kShift);
    cv::circle(canvas, fixed_point(at(fitted)), radius << kShift,
               contour ? cv::Scalar(0, 140, 255) : cv::Scalar(230, 120, 20), cv::FILLED,
               cv::LINE_AA, kShift);
  }
}

}  // namespace mien::cli
