// A curve from linear values to 8-bit codes (sRGB display codes, say), evaluated by a table of
// the codes' steps instead of its formula: a power and a rounding per value cost more than a
// table lookup, and a frame has millions of values. Exact: for a formula that never decreases
// over the floats of [0, 1], the code of v there is the number of steps at or below v, found
// from 4,096 equal intervals of [0, 1]; values outside (0, 1] (and NaN) are given to the
// formula itself.
#pragma once

#include <array>

namespace mien {

class ByteCurve {
 public:
  using Formula = unsigned char (*)(float linear);
  // `formula` must never decrease over the floats of [0, 1]; the constructor checks it beside
  // every step it finds and at the start of every interval, and throws mien::Error where it
  // does not hold.
  explicit ByteCurve(Formula formula);

  unsigned char operator()(float linear) const {
    // 0 and -0 too: the steps' search never asked the formula of -0, and 0 is cheap for it.
    if (!(linear > 0.0f && linear <= 1.0f)) return formula_(linear);
    int code = first_code_[min(kIntervals - 1, static_cast<int>(linear * kIntervals))];
    // The steepest part of a display curve (near 0) steps about once per interval.
    while (code < 255 && steps_[code] <= linear) ++code;
    return static_cast<unsigned char>(code);
  }

 private:
  static constexpr int kIntervals = 4096;  // a power of two: v × 4096 and its floor are exact
  Formula formula_;
  std::array<float, 255>
      steps_;  // steps_[k]: the least float in [0, 1] whose code is above k (2 when none)
  std::array<unsigned char, kIntervals> first_code_;  // the code at i / 4096
  static int min(int a, int b) { return a < b ? a : b; }
};

}  // namespace mien
