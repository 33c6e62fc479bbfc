// Pixels the host hands to plug-ins: RGBA float, addressed the OFX way (bottom row first
// through `data` and `row_bytes`, which is negative for images kept in a file's top-down
// order, so a frame read from disk is shown to plug-ins without a copy).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ofxCore.h"

namespace mien::render {

struct HostImage {
  OfxRectI bounds{0, 0, 0, 0};  // pixel coordinates at `render_scale`
  std::vector<float> storage;
  float* data = nullptr;        // pixel (bounds.x1, bounds.y1)
  std::ptrdiff_t row_bytes = 0;
  double pixel_aspect = 1.0;
  double render_scale = 1.0;
  std::string premultiplication;  // kOfxImagePreMultiplied, ...
  std::string unique_id;

  int width() const { return bounds.x2 - bounds.x1; }
  int height() const { return bounds.y2 - bounds.y1; }
  float* pixel(int x, int y) {
    return reinterpret_cast<float*>(reinterpret_cast<char*>(data) +
                                    (y - bounds.y1) * row_bytes) +
           4 * (x - bounds.x1);
  }
  const float* pixel(int x, int y) const { return const_cast<HostImage*>(this)->pixel(x, y); }
};

// A zero-filled image over `bounds`, bottom row first, rows packed.
std::shared_ptr<HostImage> make_image(const OfxRectI& bounds);

// Box-filters `image` (at its own scale) down by the integer factor `factor`.
std::shared_ptr<HostImage> downscale(const HostImage& image, int factor);

}  // namespace mien::render
