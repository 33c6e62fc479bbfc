// A turned and cropped view of an 8-bit grey image, and the map between the two: dlib's
// detector and 68-point predictor were trained on upright faces, so a face rolled by θ is
// looked at in a view turned by θ, where it stands upright, and the points found there are
// mapped back. Private to the tracker (core/src/track/landmark_tracker.cpp).
//
// Coordinates are continuous, pixel (i, j) covering [i, i+1) × [j, j+1), as in
// mien/image/image_coordinates.hpp, in both the image and the view.
#pragma once

#include <dlib/array2d.h>

#include <Eigen/Core>

namespace mien {

using GrayImage = dlib::array2d<unsigned char>;

struct RotatedView {
  GrayImage gray;
  Eigen::Vector2d image_centre{0, 0};  // the image point at the view's centre
  Eigen::Vector2d view_centre{0, 0};
  double angle = 0;  // radians, clockwise on screen (y down): the view's x axis in the image

  Eigen::Matrix2d rotation() const;  // view directions -> image directions
  Eigen::Matrix2Xd to_image(const Eigen::Matrix2Xd& view_points) const;
  Eigen::Matrix2Xd to_view(const Eigen::Matrix2Xd& image_points) const;
};

// A width × height view of `image` centred on `centre` whose x axis runs along `angle`
// (bilinear, black outside the image).
RotatedView rotated_view(const GrayImage& image, const Eigen::Vector2d& centre, double angle,
                         int width, int height);

// The whole image turned by `angle` on a canvas that holds all of it.
RotatedView rotated_whole(const GrayImage& image, double angle);

// The roll of a 68-point (iBUG) face: the angle of the line from the centre of the eye on
// the image's left (points 36-41) to the other's (42-47), clockwise on screen.
double eye_line_angle(const Eigen::Matrix2Xd& points);

}  // namespace mien
