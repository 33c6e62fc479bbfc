#include "mien/pixels/display_code.hpp"

#include <algorithm>
#include <cmath>

#include "mien/image/byte_curve.hpp"

namespace mien {

unsigned char display_code_by_formula(float linear) {
  if (!std::isfinite(linear)) return 0;
  const float y = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = y <= 0.0031308f ? 12.92f * y : 1.055f * std::pow(y, 1 / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(encoded * 255.0f));
}

unsigned char display_code(float linear) {
  static const ByteCurve curve(display_code_by_formula);
  return curve(linear);
}

}  // namespace mien
