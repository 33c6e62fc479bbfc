// The shot's frame rate as it travels with the data: the frames' EXR header
// (framesPerSecond, a rational), the landmark track's and the fit's optional "frame_rate",
// and the rate the retime converts its limits in seconds with (mien/edit/retime.hpp).
#pragma once

#include <optional>
#include <string>

#include "mien/base/error.hpp"

namespace mien {

// What the retime assumes when neither the fit nor an option states a rate (and says so):
// franck's and cap12's PAL 25 fps, at which the limits in frames were chosen.
constexpr double kAssumedFrameRate = 25;

// Frames per second as OpenEXR stores it (framesPerSecond; OpenImageIO's "FramesPerSecond",
// int[2]): 30000/1001 for NTSC's 29.97 stays exact.
struct FrameRateRatio {
  int numerator = 0;
  int denominator = 1;
  double value() const { return static_cast<double>(numerator) / denominator; }
  bool operator==(const FrameRateRatio& other) const {
    // 50/2 and 25/1 are the same rate.
    return static_cast<long long>(numerator) * other.denominator ==
           static_cast<long long>(other.numerator) * denominator;
  }
  bool operator!=(const FrameRateRatio& other) const { return !(*this == other); }
};

// A rate a sidecar, an option or a header may state: positive and finite.
bool is_valid_frame_rate(double fps);
// Throws mien::Error at `where` ("is -25: a frame rate is a positive number of frames per
// second") unless it is valid.
void require_valid_frame_rate(double fps, const ErrorContext& where);
// The same for a header's ratio (a zero or negative numerator or denominator).
void require_valid_frame_rate(const FrameRateRatio& fps, const ErrorContext& where);

// "25", "29.97" (30000/1001 to 4 digits), "59.94": how messages print a rate.
std::string format_frame_rate(double fps);

}  // namespace mien
