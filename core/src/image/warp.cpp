#include "mien/image/warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "mien/base/error.hpp"

namespace mien {
namespace {

// Catmull-Rom weights for a fractional offset t in [0, 1).
void cubic_weights(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2 * t2 - t);
  w[1] = 0.5f * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5f * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}

// Four channels as one vector (GCC's and Clang's vector extensions), for a point whose 4 × 4
// taps, from (x0, y0), lie inside the image: the compiler does not vectorise the general
// loops below by itself (the blend's remap of a 1080p frame: 46-53 ms, against 68-73 ms). Per
// channel the same operations in the same order as the general path, so the same bits
// (WarpTest compares the two).
using Float4 = float __attribute__((vector_size(16)));
using Int4 = int __attribute__((vector_size(16)));

// std::isfinite(v) ? v : 0 for each lane.
Float4 finite_or_zero(Float4 v) {
  const Int4 bits = (Int4)v;  // a cast between vectors of one size keeps the bits
  const Int4 finite = (bits & 0x7fffffff) < 0x7f800000;  // below infinity's exponent; NaN is above
  return (Float4)(bits & finite);
}

Float4 finite_pixel(const float* pixel) {
  Float4 v;
  std::memcpy(&v, pixel, sizeof v);
  return finite_or_zero(v);
}

void sample_four_channels_inside(const ConstImageView& image, int x0, int y0, const float wx[4],
                                 const float wy[4], float* out) {
  const auto tap = [&](int i, int j) { return finite_pixel(image.pixel(x0 + i, y0 + j)); };
  Float4 sum = {0, 0, 0, 0};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) sum += (wx[i] * wy[j]) * tap(i, j);
  Float4 low = {INFINITY, INFINITY, INFINITY, INFINITY}, high = -low;
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i) {
      const Float4 value = tap(i, j);
      low = value < low ? value : low;     // std::min(low, value)
      high = high < value ? value : high;  // std::max(high, value)
    }
  const Float4 clamped = sum < low ? low : (high < sum ? high : sum);  // std::clamp
  std::memcpy(out, &clamped, sizeof clamped);
}

// The sampler for `Channels` channels known when compiled (0: `channels` at run time): for
// the usual 3 and 4 the compiler unrolls the channel loops (the blend's remap of a 1080p
// frame: 74 ms, against 97 ms with the count known only at run time); four channels inside
// the image take the vector path above. The same arithmetic in the same order throughout.
template <int Channels>
void sample_bicubic_with(const ConstImageView& image, double x, double y, int run_time_channels,
                         float* out) {
  const int channels = Channels > 0 ? Channels : run_time_channels;
  const double fx = x - 0.5, fy = y - 0.5;
  const double floor_x = std::floor(fx), floor_y = std::floor(fy);
  const int ix = static_cast<int>(std::clamp(floor_x, -1e6, 1e6)), iy = static_cast<int>(std::clamp(floor_y, -1e6, 1e6));
  float wx[4], wy[4];
  cubic_weights(static_cast<float>(fx - floor_x), wx);
  cubic_weights(static_cast<float>(fy - floor_y), wy);
  const Rect& b = image.bounds;
  if (Channels == 4 && ix - 1 >= b.x && iy - 1 >= b.y && ix + 2 < b.x + b.width &&
      iy + 2 < b.y + b.height)
    return sample_four_channels_inside(image, ix - 1, iy - 1, wx, wy, out);
  float low[8], high[8], sum[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::fill(low, low + 8, INFINITY);
  std::fill(high, high + 8, -INFINITY);
  // Inside the image (nearly always) the taps need no clamping.
  const bool inside = ix - 1 >= b.x && iy - 1 >= b.y && ix + 2 < b.x + b.width && iy + 2 < b.y + b.height;
  for (int j = 0; j < 4; ++j) {
    const int sy = inside ? iy - 1 + j : std::clamp(iy - 1 + j, b.y, b.y + b.height - 1);
    const float* row = inside ? image.pixel(ix - 1, sy) : nullptr;
    for (int i = 0; i < 4; ++i) {
      const float* pixel =
          inside ? row + i * image.channels : image.pixel(std::clamp(ix - 1 + i, b.x, b.x + b.width - 1), sy);
      const float weight = wx[i] * wy[j];
      // Only the four nearest pixels bound the result: the outer ring's weights are the
      // negative lobes that overshoot at edges.
      const bool nearest = (i == 1 || i == 2) && (j == 1 || j == 2);
      for (int c = 0; c < channels; ++c) {
        const float value = std::isfinite(pixel[c]) ? pixel[c] : 0.0f;
        sum[c] += weight * value;
        if (nearest) low[c] = std::min(low[c], value), high[c] = std::max(high[c], value);
      }
    }
  }
  for (int c = 0; c < channels; ++c) out[c] = std::clamp(sum[c], low[c], high[c]);
}

}  // namespace

void sample_bicubic(const ConstImageView& image, double x, double y, int channels, float* out) {
  if (channels == 4) return sample_bicubic_with<4>(image, x, y, 4, out);
  if (channels == 3) return sample_bicubic_with<3>(image, x, y, 3, out);
  sample_bicubic_with<0>(image, x, y, channels, out);
}

void warp_through_flow(const ConstImageView& source, const ConstImageView& flow, int channels,
                       const ImageView& out, const Rect& roi) {
  if (channels < 1 || channels > 8 || channels > source.channels || channels > out.channels)
    throw Error({}, "warp: 1 to 8 channels, no more than the images hold");
  if (flow.channels < 4 || !contains(flow.bounds, roi) || !contains(out.bounds, roi))
    throw Error({}, "warp: the flow needs 4 channels, and flow and output must cover the region");
  for (int y = roi.y; y < roi.y + roi.height; ++y)
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const float* f = flow.pixel(x, y);
      float* pixel = out.pixel(x, y);
      if (!(f[3] > 0)) {
        std::fill(pixel, pixel + channels, 0.0f);
        continue;
      }
      sample_bicubic(source, x + 0.5 + f[0], y + 0.5 + f[1], channels, pixel);
    }
}

}  // namespace mien
