#include "canvas.hpp"

#include "mien/image/image.hpp"

namespace mien::cli {

void write_canvas(const std::string& path, const cv::Mat& canvas) {
  Image image;
  image.data_window = image.display_window = {0, 0, canvas.cols, canvas.rows};
  image.channels = {"R", "G", "B"};
  image.file_pixel_type = PixelType::uint8;
  image.pixels.resize(image.value_count());
  for (int y = 0; y < canvas.rows; ++y)
    for (int x = 0; x < canvas.cols; ++x) {
      const cv::Vec3b bgr = canvas.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = bgr[2 - c] / 255.0f;
    }
  write_image(path, image);
}

}  // namespace mien::cli
