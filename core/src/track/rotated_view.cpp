#include "track/rotated_view.hpp"

#include <dlib/image_processing/generic_image.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mien {
namespace {

// dlib's image as an OpenCV matrix over the same bytes (no copy).
cv::Mat as_mat(const GrayImage& image) {
  return cv::Mat(static_cast<int>(image.nr()), static_cast<int>(image.nc()), CV_8UC1,
                 const_cast<void*>(dlib::image_data(image)),
                 static_cast<size_t>(dlib::width_step(image)));
}

}  // namespace

Eigen::Matrix2d RotatedView::rotation() const {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Matrix2Xd RotatedView::to_image(const Eigen::Matrix2Xd& view_points) const {
  return (rotation() * (view_points.colwise() - view_centre)).colwise() + image_centre;
}

Eigen::Matrix2Xd RotatedView::to_view(const Eigen::Matrix2Xd& image_points) const {
  return (rotation().transpose() * (image_points.colwise() - image_centre)).colwise() + view_centre;
}

RotatedView rotated_view(const GrayImage& image, const Eigen::Vector2d& centre, double angle,
                         int width, int height) {
  RotatedView view;
  view.image_centre = centre;
  view.view_centre = Eigen::Vector2d(0.5 * width, 0.5 * height);
  view.angle = angle;
  view.gray.set_size(height, width);
  // OpenCV addresses pixels by index (centre of pixel 0 at 0): image index = R · view index
  // + t, where t carries the half-pixel offsets of both continuous coordinates.
  const Eigen::Matrix2d r = view.rotation();
  const Eigen::Vector2d half(0.5, 0.5);
  const Eigen::Vector2d t = r * (half - view.view_centre) + centre - half;
  const cv::Mat map = (cv::Mat_<double>(2, 3) << r(0, 0), r(0, 1), t.x(), r(1, 0), r(1, 1), t.y());
  cv::Mat out = as_mat(view.gray);  // warpAffine writes into dlib's pixels: same size and type
  cv::warpAffine(as_mat(image), out, map, out.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  return view;
}

RotatedView rotated_whole(const GrayImage& image, double angle) {
  const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
  const double w = static_cast<double>(image.nc()), h = static_cast<double>(image.nr());
  return rotated_view(image, Eigen::Vector2d(0.5 * w, 0.5 * h), angle,
                      static_cast<int>(std::ceil(w * c + h * s)),
                      static_cast<int>(std::ceil(w * s + h * c)));
}

double eye_line_angle(const Eigen::Matrix2Xd& points) {
  const Eigen::Vector2d left = points.middleCols(36, 6).rowwise().mean(),
                        right = points.middleCols(42, 6).rowwise().mean();
  return std::atan2(right.y() - left.y(), right.x() - left.x());
}

}  // namespace mien
