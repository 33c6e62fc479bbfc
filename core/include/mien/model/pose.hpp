// The weak-perspective camera of §3.1.1 (Eq. 2): a landmark X (model coordinates, cm: x to
// the subject's left, y up, z toward the camera) lands at
//     x = scale · F · (R X)_xy + translation,   F = diag(1, −1)  (image y points down),
// with R = Rz(roll) · Ry(yaw) · Rx(pitch). Scale is pixels per cm; translation is in image
// coordinates (mien/image/image_coordinates.hpp).
//
// Non-square pixels (anamorphic, DV, phone footage): the camera itself is square, so scale
// counts square pixels (the frame's rows) per cm, and a frame pixel is `pixel_aspect` of
// those wide; projecting divides the x of scale · F · (R X) by it before adding the
// translation, which stays in the frame's own pixels. The fit runs with 1 on landmarks
// already made square and sets the aspect on the poses it returns (docs/fitting.md).
#pragma once

#include <Eigen/Core>

namespace mien {

struct Pose {
  double pitch_degrees = 0;
  double yaw_degrees = 0;
  double roll_degrees = 0;
  double scale = 1;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double pixel_aspect = 1;  // width / height of a frame pixel; 1: square pixels
};

Eigen::Matrix3d rotation_matrix(const Pose& pose);
// The pose a fraction `after_weight` of the way from `before` to `after` (angles, scale and
// translation linearly: neighbouring frames' poses differ by a few degrees at most).
Pose interpolate_pose(const Pose& before, const Pose& after, double after_weight);
// The 2 × 3 matrix diag(1 / pixel_aspect, 1) · scale · F · R(0:2, :).
Eigen::Matrix<double, 2, 3> projection_matrix(const Pose& pose);
// The pose `square` (pixel_aspect 1, fitted to landmarks whose x was multiplied by
// `pixel_aspect`) as one that projects to the frame's own pixels: the same scale and angles,
// x of the translation divided by the aspect. The identity for 1.
Pose with_pixel_aspect(const Pose& square, double pixel_aspect);
// Projects 3 × K model points to 2 × K image points.
Eigen::Matrix2Xd project(const Pose& pose, const Eigen::Matrix3Xd& points);

// Closed-form scaled-orthographic estimate (Hartley & Zisserman's affine camera, then the
// nearest scaled rotation): the least-squares affine map of the weighted points, its two
// rows orthonormalised by SVD. Used to start the Levenberg–Marquardt pose fit. It and
// fit_pose work in square pixels: they read and return poses of pixel_aspect 1.
Pose estimate_pose_linear(const Eigen::Matrix3Xd& model_points,
                          const Eigen::Matrix2Xd& image_points, const Eigen::VectorXd& weights);

// §3.1.1: the pose minimising Σ_k w_k ‖project(X_k) − y_k‖² by Levenberg–Marquardt
// (Ceres' TinySolver; only the six pose parameters vary) from `initial`. Never returns a
// pose with a higher cost than `initial` (LM accepts only steps that lower it).
Pose fit_pose(const Eigen::Matrix3Xd& model_points, const Eigen::Matrix2Xd& image_points,
              const Eigen::VectorXd& weights, const Pose& initial);

// Σ_k w_k ‖project(X_k) − y_k‖².
double pose_cost(const Pose& pose, const Eigen::Matrix3Xd& model_points,
                 const Eigen::Matrix2Xd& image_points, const Eigen::VectorXd& weights);

}  // namespace mien
