// A shaded picture of a face mesh (orthographic, Lambert lighting, z-buffered) for
// inspecting models and fits: `mien model render` and the figures under docs/.
#pragma once

#include <Eigen/Core>

#include "mien/image/image.hpp"

namespace mien {

struct MeshView {
  int width = 320;
  int height = 400;
  double yaw_degrees = 0;    // turn of the head about the vertical axis, positive to its left
  double pixels_per_cm = 0;  // 0: frame the mesh's bounding box
  Eigen::Vector2d centre_cm =
      Eigen::Vector2d::Zero();  // model (x, y) at the image centre, when framed by hand
};

// The view that fits `shape` (3 × N, cm) into the picture with a small margin.
MeshView frame_mesh(const Eigen::Matrix3Xd& shape, int width, int height);

// RGBA image (display-referred grey shading, alpha = coverage), 8-bit when written.
Image render_mesh(const Eigen::Matrix3Xd& shape, const Eigen::Matrix3Xi& triangles,
                  const Eigen::Matrix3Xd& normals, const MeshView& view);

}  // namespace mien
