// The 8-bit display code DIS matches (background_flow.cpp): linear light through the sRGB
// curve, rounded to 0..255. Encoded values spread shadows and highlights the way the eye (and
// the tracker) sees them.
#pragma once

namespace mien {

// The code of a linear value (luma), by its formula: clamped to [0, 1], the sRGB curve (a
// power per value), rounded. Non-finite values give 0.
unsigned char display_code_by_formula(float linear);

// The same code without a power, by the formula's steps (mien/image/byte_curve.hpp). The same
// result as the formula for every float in [0, 1] (byte_curve_exhaustive_test, `long`, asks
// both of each) and for every other value (DisplayCodeTest); about a fifth of the background
// flow's time at 1080p was the formula's power and rounding.
unsigned char display_code(float linear);

}  // namespace mien
