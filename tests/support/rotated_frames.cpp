#include "rotated_frames.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mien::test {
namespace {

Eigen::Matrix2d rotation(double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace

Image rotate_frame(const Image& frame, double degrees) {
  const int w = frame.data_window.width, h = frame.data_window.height, n = frame.channel_count();
  cv::Mat source(h, w, CV_32FC(n), const_cast<float*>(frame.pixels.data()));
  // Output index p -> source index: q = R⁻¹ (p - c) + c, centres of pixels at index + 0.5.
  const Eigen::Matrix2d back = rotation(degrees).transpose();
  const Eigen::Vector2d c(0.5 * w - 0.5, 0.5 * h - 0.5), t = c - back * c;
  const cv::Mat map =
      (cv::Mat_<double>(2, 3) << back(0, 0), back(0, 1), t.x(), back(1, 0), back(1, 1), t.y());
  Image out = frame;
  cv::Mat target(h, w, CV_32FC(n), out.pixels.data());
  cv::warpAffine(source, target, map, target.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

Eigen::Matrix2Xd rotate_points(const Eigen::Matrix2Xd& points, double degrees, int width,
                               int height) {
  const Eigen::Vector2d c(0.5 * width, 0.5 * height);
  return (rotation(degrees) * (points.colwise() - c)).colwise() + c;
}

}  // namespace mien::test
