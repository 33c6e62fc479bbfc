// The weak-perspective camera of §3.1.1 (Eq. 2): a landmark X (model coordinates, cm: x to
// the subject's left, y up, z toward the camera) lands at
//     x = scale · F · (R X)_xy + translation,   F = diag(1, −1)  (image y points down),
// with R = Rz(roll) · Ry(yaw) · Rx(pitch). Scale is pixels per cm; translation is in image
// coordinates (image_coordinates.hpp).
#pragma once

#include <Eigen/Core>

namespace mien {

struct Pose {
  double pitch_degrees = 0;
  double yaw_degrees = 0;
  double roll_degrees = 0;
  double scale = 1;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
};

Eigen::Matrix3d rotation_matrix(const Pose& pose);
// The 2 × 3 matrix scale · F · R(0:2, :).
Eigen::Matrix<double, 2, 3> projection_matrix(const Pose& pose);
// Projects 3 × K model points to 2 × K image points.
Eigen::Matrix2Xd project(const Pose& pose, const Eigen::Matrix3Xd& points);

// Closed-form scaled-orthographic estimate (Hartley & Zisserman's affine camera, then the
// nearest scaled rotation): the least-squares affine map of the weighted points, its two
// rows orthonormalised by SVD. Used to start the Levenberg–Marquardt pose fit.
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
