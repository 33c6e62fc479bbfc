#include "track/square_pixels.hpp"

#include <dlib/image_transforms.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace mien {

double resample_to_square_pixels(GrayImage& gray, double pixel_aspect) {
  if (pixel_aspect == 1 || gray.nc() == 0 || gray.nr() == 0) return 1.0;
  const long width = std::max(1L, std::lround(gray.nc() * pixel_aspect));
  if (width == gray.nc()) return 1.0;
  // OpenCV's resize maps pixel centres continuously (x' = x · width / nc), the mapping the
  // header promises. Area averaging when narrowing (no aliasing of the eyes' fine detail),
  // bilinear when widening.
  const cv::Mat from(static_cast<int>(gray.nr()), static_cast<int>(gray.nc()), CV_8UC1,
                     dlib::image_data(gray), static_cast<size_t>(dlib::width_step(gray)));
  cv::Mat to;
  cv::resize(from, to, cv::Size(static_cast<int>(width), static_cast<int>(gray.nr())), 0, 0,
             width < gray.nc() ? cv::INTER_AREA : cv::INTER_LINEAR);
  const double x_scale = static_cast<double>(width) / static_cast<double>(gray.nc());
  GrayImage square;
  square.set_size(to.rows, to.cols);
  for (int y = 0; y < to.rows; ++y) std::copy_n(to.ptr<unsigned char>(y), to.cols, &square[y][0]);
  dlib::swap(gray, square);
  return x_scale;
}

}  // namespace mien
