#include "mien/pixels/display_code.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mien {
namespace {

constexpr int kIntervals = 4096;  // a power of two: y × 4096 and its floor are exact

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

struct CodeTable {
  // steps[k]: the least float in [0, 1] whose code is above k (k = 0..254).
  std::array<float, 255> steps;
  // first_code[i]: the code at i / 4096, where interval i starts.
  std::array<unsigned char, kIntervals> first_code;

  CodeTable() {
    // Non-negative floats order as their bits do, so each step is a binary search on bits.
    const std::uint32_t one = bits_of_float(1.0f);
    for (int k = 0; k < 255; ++k) {
      std::uint32_t low = 0, high = one;  // the code at `high` is above k; 255 at 1
      while (low < high) {
        const std::uint32_t middle = low + (high - low) / 2;
        if (display_code_by_formula(float_of_bits(middle)) > k)
          high = middle;
        else
          low = middle + 1;
      }
      steps[k] = float_of_bits(low);
    }
    for (int i = 0; i < kIntervals; ++i)
      first_code[i] = display_code_by_formula(static_cast<float>(i) / kIntervals);
  }
};

const CodeTable& code_table() {
  static const CodeTable table;
  return table;
}

}  // namespace

unsigned char display_code_by_formula(float linear) {
  if (!std::isfinite(linear)) return 0;
  const float y = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = y <= 0.0031308f ? 12.92f * y : 1.055f * std::pow(y, 1 / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(encoded * 255.0f));
}

unsigned char display_code(float linear) {
  if (!std::isfinite(linear)) return 0;
  const float y = std::clamp(linear, 0.0f, 1.0f);
  const CodeTable& table = code_table();
  const int interval = std::min(kIntervals - 1, static_cast<int>(y * kIntervals));
  int code = table.first_code[interval];
  // The steepest part of the curve (near 0) steps about once per interval.
  while (code < 255 && table.steps[code] <= y) ++code;
  return static_cast<unsigned char>(code);
}

}  // namespace mien
