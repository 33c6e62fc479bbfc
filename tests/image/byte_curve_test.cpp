// A byte curve's table against its formula: the preview's sRGB codes (in double precision) and
// a curve that steps only once, for every 61st float in [0, 1], the floats next to each step,
// values outside [0, 1] and non-finite ones; a formula that decreases, refused; and (`long`)
// the two curves in use on every float of [0, 1].
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "mien/base/error.hpp"
#include "mien/image/byte_curve.hpp"
#include "mien/image/srgb.hpp"
#include "mien/pixels/display_code.hpp"

namespace mien {
namespace {

unsigned char srgb_code(float linear) {
  return static_cast<unsigned char>(std::lround(255.0 * srgb_encode(linear)));
}
unsigned char one_step(float linear) { return linear >= 0.7f ? 9 : 3; }  // NaN: 3
unsigned char falls(float linear) {
  return linear < 0.5f ? static_cast<unsigned char>(200 * linear) : 10;
}

void expect_curve_is_formula(ByteCurve::Formula formula) {
  const ByteCurve curve(formula);
  std::uint32_t one;
  const float one_float = 1.0f;
  std::memcpy(&one, &one_float, sizeof one);
  long differing = 0;
  for (std::uint32_t bits = 0; bits <= one; bits += 61) {
    float v;
    std::memcpy(&v, &bits, sizeof v);
    differing += curve(v) != formula(v);
    // Beside any step the curve must change where the formula does.
    const float next = std::nextafter(v, 2.0f);
    differing += curve(next) != formula(next);
  }
  EXPECT_EQ(differing, 0);
  const float outside[] = {-0.0f,
                           -1.0f,
                           1.0f,
                           1.0000001f,
                           7.0f,
                           std::numeric_limits<float>::infinity(),
                           -std::numeric_limits<float>::infinity(),
                           std::numeric_limits<float>::quiet_NaN(),
                           std::numeric_limits<float>::denorm_min()};
  for (const float v : outside) EXPECT_EQ(curve(v), formula(v)) << v;
}

TEST(ByteCurveTest, ThePreviewsSrgbCodesAreTheFormulas) { expect_curve_is_formula(srgb_code); }

TEST(ByteCurveTest, ACurveWithOneStepHasItWhereTheFormulaDoes) {
  expect_curve_is_formula(one_step);
  const ByteCurve curve(one_step);
  EXPECT_EQ(curve(std::nextafter(0.7f, 0.0f)), 3);
  EXPECT_EQ(curve(0.7f), 9);
}

TEST(ByteCurveTest, AFormulaThatDecreasesIsRefused) { EXPECT_THROW(ByteCurve{falls}, Error); }

// Every float of [0, 1], about a billion, through both curves in use: a formula whose rounding
// made it step down and up again between two found steps would show here. Disabled in the
// ordinary run (a minute under instrumentation); byte_curve_exhaustive_test runs it, `long`.
TEST(ByteCurveExhaustive, DISABLED_TheCurvesInUseAreTheirFormulasOnEveryFloatOfZeroToOne) {
  const ByteCurve preview(srgb_code);
  std::uint32_t one;
  const float one_float = 1.0f;
  std::memcpy(&one, &one_float, sizeof one);
  long preview_differs = 0, display_differs = 0;
  for (std::uint32_t bits = 0; bits <= one; ++bits) {
    float v;
    std::memcpy(&v, &bits, sizeof v);
    preview_differs += preview(v) != srgb_code(v);
    display_differs += display_code(v) != display_code_by_formula(v);
  }
  EXPECT_EQ(preview_differs, 0);
  EXPECT_EQ(display_differs, 0);
}

}  // namespace
}  // namespace mien
