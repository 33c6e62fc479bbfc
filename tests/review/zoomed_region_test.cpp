// Enlarged frame regions for figure overlays: exact at the source's pixel centres, views
// addressed in zoomed image coordinates, refusals of regions outside the frame, and the
// display encoding of review PNGs.
#include "mien/review/zoomed_region.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mien/base/error.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;

Image random_frame(int width, int height) {
  Image frame;
  frame.data_window = frame.display_window = {0, 0, width, height};
  frame.channels = {"R", "G", "B", "A"};
  frame.pixels.resize(frame.value_count());
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(0, 2);
  for (float& v : frame.pixels) v = value(random);
  return frame;
}

TEST(ZoomedRegionTest, EveryZoomthPixelIsTheSourcePixelExactly) {
  const Image frame = random_frame(40, 30);
  const Rect region{5, 7, 20, 12};
  const ZoomedRegion zoomed = zoom_region(frame, region, 3);
  ASSERT_EQ(zoomed.image.data_window.width, 60);
  ASSERT_EQ(zoomed.image.data_window.height, 36);
  // Output pixel 3k + 1 has its centre on source pixel k's centre.
  for (int y = 0; y < region.height; ++y)
    for (int x = 0; x < region.width; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(zoomed.image.at(3 * x + 1, 3 * y + 1, c), frame.at(region.x + x, region.y + y, c))
            << x << "," << y;
  EXPECT_EQ(zoomed.image.at(0, 0, 3), 1.0f);
}

TEST(ZoomedRegionTest, TheViewIsAddressedInZoomedImageCoordinates) {
  ZoomedRegion zoomed = zoom_region(random_frame(40, 30), {5, 7, 20, 12}, 4);
  const ImageView view = zoomed.view();
  EXPECT_EQ(view.bounds, (Rect{20, 28, 80, 48}));
  // Image point (5, 7), the region's corner, drawn at zoom 4 lands on the image's first pixel.
  view.pixel(20, 28)[0] = -1;
  EXPECT_EQ(zoomed.image.at(0, 0, 0), -1.0f);
  view.pixel(99, 75)[1] = -2;
  EXPECT_EQ(zoomed.image.at(79, 47, 1), -2.0f);
}

TEST(ZoomedRegionTest, RegionsOutsideTheFrameAndBadZoomsAreRefused) {
  const Image frame = random_frame(40, 30);
  try {
    zoom_region(frame, {30, 0, 20, 10}, 2);
    ADD_FAILURE() << "accepted a region past the right edge";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "region");
    EXPECT_THAT(error.message(), HasSubstr("20x10 at (30, 0)"));
    EXPECT_THAT(error.message(), HasSubstr("40x30 at (0, 0)"));
  }
  EXPECT_THROW(zoom_region(frame, {0, 0, 0, 10}, 2), Error);
  EXPECT_THROW(zoom_region(frame, {0, 0, 10, 10}, 0), Error);
  EXPECT_THROW(zoom_region(frame, {0, 0, 10, 10}, 17), Error);
}

TEST(ZoomedRegionTest, DisplayEncodingIsTheSrgbCurveClamped) {
  Image linear = random_frame(4, 1);
  const float values[4] = {0.5f, 0.002f, 2.0f, std::numeric_limits<float>::quiet_NaN()};
  for (int x = 0; x < 4; ++x) linear.at(x, 0, 0) = values[x];
  const Image shown = display_encoded(linear);
  EXPECT_EQ(shown.channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(shown.file_pixel_type, PixelType::uint8);
  EXPECT_NEAR(shown.at(0, 0, 0), 0.735357, 1e-5);  // IEC 61966-2-1 at linear 0.5
  EXPECT_NEAR(shown.at(1, 0, 0), 12.92 * 0.002, 1e-6);
  EXPECT_EQ(shown.at(2, 0, 0), 1.0f);
  EXPECT_EQ(shown.at(3, 0, 0), 0.0f);
}

}  // namespace
}  // namespace mien
