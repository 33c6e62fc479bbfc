#include "mien/image/byte_curve.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#include "mien/base/error.hpp"

namespace mien {
namespace {

float float_of_bits(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::uint32_t bits_of_float(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace

ByteCurve::ByteCurve(Formula formula) : formula_(formula) {
  // Non-negative floats order as their bits do, so each step is a binary search on bits.
  const std::uint32_t one = bits_of_float(1.0f);
  for (int k = 0; k < 255; ++k) {
    if (formula(1.0f) <= k) {  // no float of [0, 1] has a code above k
      steps_[k] = 2.0f;
      continue;
    }
    std::uint32_t low = 0, high = one;  // the code at `high` is above k
    while (low < high) {
      const std::uint32_t middle = low + (high - low) / 2;
      if (formula(float_of_bits(middle)) > k)
        high = middle;
      else
        low = middle + 1;
    }
    steps_[k] = float_of_bits(low);
    // A curve that decreased somewhere would make the count wrong: check the step's sides.
    if (formula(steps_[k]) <= k || (low > 0 && formula(float_of_bits(low - 1)) > k) ||
        (k > 0 && steps_[k] < steps_[k - 1]))
      throw Error({}, "byte curve: the formula decreases near " + std::to_string(steps_[k]));
  }
  // Each interval's first code, which must be the count of steps at or below its start: a
  // formula that rose and fell between the steps' searches is caught here.
  int code = 0;
  for (int i = 0; i < kIntervals; ++i) {
    const float start = static_cast<float>(i) / kIntervals;
    while (code < 255 && steps_[code] <= start) ++code;
    if (formula(start) != code)
      throw Error({},
                  "byte curve: the formula is not non-decreasing near " + std::to_string(start));
    first_code_[i] = static_cast<unsigned char>(code);
  }
}

}  // namespace mien
