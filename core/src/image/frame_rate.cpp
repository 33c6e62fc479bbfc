#include "mien/image/frame_rate.hpp"

#include <cmath>
#include <cstdio>

namespace mien {

bool is_valid_frame_rate(double fps) { return std::isfinite(fps) && fps > 0; }

void require_valid_frame_rate(double fps, const ErrorContext& where) {
  if (!is_valid_frame_rate(fps))
    throw Error(where, "is " + format_frame_rate(fps) +
                           ": a frame rate is a positive, finite number of frames per second");
}

void require_valid_frame_rate(const FrameRateRatio& fps, const ErrorContext& where) {
  if (fps.numerator <= 0 || fps.denominator <= 0)
    throw Error(where, "is " + std::to_string(fps.numerator) + "/" +
                           std::to_string(fps.denominator) +
                           ": a frame rate is a positive number of frames per second (a wrong "
                           "header)");
}

std::string format_frame_rate(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", fps);
  return text;
}

}  // namespace mien
