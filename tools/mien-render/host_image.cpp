#include "host_image.hpp"

#include <algorithm>

namespace mien::render {

std::shared_ptr<HostImage> make_image(const OfxRectI& bounds) {
  auto image = std::make_shared<HostImage>();
  image->bounds = bounds;
  const int width = std::max(0, bounds.x2 - bounds.x1);
  const int height = std::max(0, bounds.y2 - bounds.y1);
  image->storage.assign(static_cast<size_t>(width) * height * 4 + 4, 0.0f);
  image->data = image->storage.data();
  image->row_bytes = static_cast<std::ptrdiff_t>(width) * 4 * sizeof(float);
  return image;
}

namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int ceil_div(int a, int b) { return -floor_div(-a, b); }

}  // namespace

// Output pixel (i, j) averages the source pixels [i f, (i+1) f) x [j f, (j+1) f) that the
// source holds, so images whose origin is a multiple of the factor scale exactly like a
// whole frame would.
std::shared_ptr<HostImage> downscale(const HostImage& image, int factor) {
  const OfxRectI& b = image.bounds;
  OfxRectI out_bounds{floor_div(b.x1, factor), floor_div(b.y1, factor), ceil_div(b.x2, factor),
                      ceil_div(b.y2, factor)};
  auto out = make_image(out_bounds);
  out->pixel_aspect = image.pixel_aspect;
  out->render_scale = image.render_scale / factor;
  out->premultiplication = image.premultiplication;
  for (int j = out_bounds.y1; j < out_bounds.y2; ++j) {
    for (int i = out_bounds.x1; i < out_bounds.x2; ++i) {
      double sum[4] = {0, 0, 0, 0};
      int count = 0;
      for (int y = std::max(j * factor, b.y1); y < std::min((j + 1) * factor, b.y2); ++y)
        for (int x = std::max(i * factor, b.x1); x < std::min((i + 1) * factor, b.x2); ++x) {
          const float* p = image.pixel(x, y);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
          ++count;
        }
      float* q = out->pixel(i, j);
      for (int c = 0; c < 4; ++c) q[c] = count ? static_cast<float>(sum[c] / count) : 0.0f;
    }
  }
  return out;
}

}  // namespace mien::render
