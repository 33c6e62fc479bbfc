// The sRGB transfer curve (IEC 61966-2-1): display encoding of linear light in [0, 1].
#pragma once

#include <algorithm>
#include <cmath>

namespace mien {

// Linear -> display-encoded, clamped to [0, 1]; NaN counts as black.
inline double srgb_encode(double linear) {
  if (!(linear > 0)) return 0;
  linear = std::min(linear, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace mien
