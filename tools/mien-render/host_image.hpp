// Pixels the host hands to plug-ins: float RGBA, RGB or Alpha, addressed the OFX way (bottom
// row first through `data` and `row_bytes`, which is negative for images kept in a file's
// top-down order, so a frame read from disk is shown to plug-ins without a copy).
//
// Between nodes every image is RGBA; a clip whose plug-in takes RGB or Alpha only gets its
// images mapped at the plug-in's boundary (map_components, to_rgba), so the renderer, the
// caches and the writers deal in one layout.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ofxCore.h"

namespace mien::render {

struct HostImage {
  OfxRectI bounds{0, 0, 0, 0};  // pixel coordinates at `render_scale`
  int components = 4;           // 4 RGBA, 3 RGB, 1 Alpha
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
    return reinterpret_cast<float*>(reinterpret_cast<char*>(data) + (y - bounds.y1) * row_bytes) +
           components * (x - bounds.x1);
  }
  const float* pixel(int x, int y) const { return const_cast<HostImage*>(this)->pixel(x, y); }
};

// A zero-filled image over `bounds` with `components` floats a pixel, bottom row first, rows
// packed.
std::shared_ptr<HostImage> make_image(const OfxRectI& bounds, int components = 4);

// Box-filters `image` (at its own scale) down by the integer factor `factor`.
std::shared_ptr<HostImage> downscale(const HostImage& image, int factor);

// The component layouts this host maps: kOfxImageComponentRGBA (4), RGB (3), Alpha (1);
// 0 for any other name.
int component_count(const std::string& components);
const char* component_name(int count);
// What a clip that takes `supported` gets from an RGBA input: RGBA if it takes it, else RGB,
// else Alpha; "" when it takes none of them.
std::string closest_components(const std::vector<std::string>& supported);

// An RGBA image as a plug-in that takes `components` sees it: RGB drops A, Alpha keeps A
// alone. The same image when `components` is 4.
std::shared_ptr<HostImage> map_components(const std::shared_ptr<HostImage>& rgba, int components);
// An RGB or Alpha output as the RGBA image downstream nodes get: RGB gains A = 1 (opaque),
// Alpha becomes (0, 0, 0, A). The same image when it is RGBA.
std::shared_ptr<HostImage> to_rgba(const std::shared_ptr<HostImage>& image);

}  // namespace mien::render
