// A synthetic roll: real frames turned in the image plane about their centre, and where
// points of the upright frame land in the turned one (the ground truth of a rolled track).
#pragma once

#include <Eigen/Core>

#include "mien/image/image.hpp"

namespace mien::test {

// `frame` turned by `degrees` (clockwise on screen) about its centre, on a canvas of the
// same size (the corners that leave it are lost, black comes in), bilinear.
Image rotate_frame(const Image& frame, double degrees);

// Image coordinates of the upright frame -> where they are in rotate_frame's output.
Eigen::Matrix2Xd rotate_points(const Eigen::Matrix2Xd& points, double degrees, int width,
                               int height);

}  // namespace mien::test
