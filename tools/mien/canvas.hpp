// Figures drawn with OpenCV (BGR, 8-bit) written through the project's image writer.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace mien::cli {

// Writes an 8-bit BGR canvas as an RGB image (PNG or any format OIIO writes), atomically.
void write_canvas(const std::string& path, const cv::Mat& canvas);

}  // namespace mien::cli
