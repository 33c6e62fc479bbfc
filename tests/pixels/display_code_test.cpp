// DIS's 8-bit display code by table against its formula: the same code for every 61st float
// in [0, 1] (17 million values, every interval of the table many times over), on both sides
// of each of the 255 steps, and for values outside [0, 1] and non-finite ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "mien/pixels/display_code.hpp"

namespace mien {
namespace {

float float_of_bits(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(DisplayCodeTest, TheTableGivesTheFormulasCodeForFloatsAllOverZeroToOne) {
  std::uint32_t one;
  const float one_float = 1.0f;
  std::memcpy(&one, &one_float, sizeof one);
  long differing = 0, compared = 0;
  for (std::uint32_t bits = 0; bits <= one; bits += 61, ++compared) {
    const float y = float_of_bits(bits);
    differing += display_code(y) != display_code_by_formula(y);
  }
  EXPECT_EQ(differing, 0) << "of " << compared;
  EXPECT_GT(compared, 17000000);
}

TEST(DisplayCodeTest, EachStepOfTheCodeIsWhereTheFormulasIs) {
  // Walk up from 0 one float at a time near each step: find the steps by the formula, and
  // check the table on the float below and at each.
  int steps = 0;
  float y = 0;
  for (int code = 1; code <= 255; ++code) {
    // The least float whose formula code reaches `code`, by bisection on [y, 1].
    float low = y, high = 1.0f;
    while (std::nextafter(low, 2.0f) < high) {
      const float middle = low + (high - low) / 2;
      if (display_code_by_formula(middle) >= code)
        high = middle;
      else
        low = middle;
    }
    if (display_code_by_formula(low) >= code) high = low;
    ASSERT_EQ(display_code(high), code) << "at " << high;
    ASSERT_EQ(display_code(std::nextafter(high, -1.0f)),
              display_code_by_formula(std::nextafter(high, -1.0f)))
        << "just below " << high;
    y = high, ++steps;
  }
  EXPECT_EQ(steps, 255);
}

TEST(DisplayCodeTest, ValuesOutsideZeroToOneAndNonFiniteOnesAsTheFormulaGivesThem) {
  const float values[] = {-1.0f,
                          -0.0f,
                          0.0f,
                          1.0f,
                          1.5f,
                          1e30f,
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::denorm_min()};
  for (const float v : values) EXPECT_EQ(display_code(v), display_code_by_formula(v)) << v;
  EXPECT_EQ(display_code(1.0f), 255);
  EXPECT_EQ(display_code(0.0f), 0);
  EXPECT_EQ(display_code(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace
}  // namespace mien
