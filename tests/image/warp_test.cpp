// The bicubic sampler's four-channel path (one vector for the four channels) against the
// general path, which samples each channel alone: the same bits at points all over an image,
// near its edges and off it, with NaN, infinities, signed zeros and very large values among
// the pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"
#include "mien/image/warp.hpp"

namespace mien {
namespace {

Image image_of(int width, int height, int channels) {
  Image image;
  image.data_window = image.display_window = {3, -2, width, height};  // an offset data window
  for (int c = 0; c < channels; ++c)
    image.channels.push_back(std::string(1, static_cast<char>('A' + c)));
  image.pixels.resize(image.value_count());
  return image;
}

TEST(WarpTest, FourChannelSamplesHaveTheBitsOfEachChannelSampledAlone) {
  const int width = 23, height = 17;
  Image rgba = image_of(width, height, 4);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(-2.0f, 3.0f);
  const float special[] = {std::numeric_limits<float>::quiet_NaN(),
                           std::numeric_limits<float>::infinity(),
                           -std::numeric_limits<float>::infinity(),
                           -0.0f,
                           0.0f,
                           std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::denorm_min()};
  for (size_t i = 0; i < rgba.pixels.size(); ++i)
    rgba.pixels[i] = random() % 9 == 0 ? special[random() % 7] : value(random);

  std::vector<Image> alone(4, image_of(width, height, 1));
  for (int c = 0; c < 4; ++c)
    for (size_t p = 0; p < alone[c].pixels.size(); ++p) alone[c].pixels[p] = rgba.pixels[4 * p + c];

  std::uniform_real_distribution<double> x_at(-3.0, width + 9.0), y_at(-6.0, height + 2.0);
  int compared = 0;
  for (int n = 0; n < 20000; ++n) {
    const double x = x_at(random), y = y_at(random);
    float together[4], each[4];
    sample_bicubic(view_of(rgba), x, y, 4, together);
    for (int c = 0; c < 4; ++c) sample_bicubic(view_of(alone[c]), x, y, 1, &each[c]);
    for (int c = 0; c < 4; ++c) {
      ASSERT_EQ(0, std::memcmp(&together[c], &each[c], sizeof(float)))
          << "channel " << c << " at " << x << ", " << y << ": " << together[c] << " against "
          << each[c];
      ++compared;
    }
  }
  EXPECT_EQ(compared, 80000);
}

}  // namespace
}  // namespace mien
