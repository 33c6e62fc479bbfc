// Images fetched from clips, as plain views: pointer, bounds, row bytes (negative when the
// host keeps rows top down), components, depth, premultiplication, pixel aspect and render
// scale. The view is this layer's own struct; conversion to core's image view type happens
// where a node calls core.
#pragma once

#include <cstddef>
#include <string>

#include "mien/ofx/property_set.hpp"
#include "ofxImageEffect.h"

namespace mien::ofx {

enum class BitDepth { none, byte, short_int, half, real };
enum class Premultiplication { opaque, premultiplied, unpremultiplied };

BitDepth bit_depth_from(const std::string& ofx);
Premultiplication premultiplication_from(const std::string& ofx);
const char* to_ofx(Premultiplication premultiplication);
int component_count(const std::string& ofx_components);  // RGBA 4, RGB 3, Alpha 1, else 0

struct PixelView {
  void* data = nullptr;  // pixel (bounds.x1, bounds.y1), the bottom-left one
  OfxRectI bounds{0, 0, 0, 0};
  std::ptrdiff_t row_bytes = 0;
  int components = 0;
  BitDepth depth = BitDepth::none;
  Premultiplication premultiplication = Premultiplication::opaque;
  double pixel_aspect = 1.0;
  OfxPointD render_scale{1.0, 1.0};

  bool contains(int x, int y) const {
    return x >= bounds.x1 && x < bounds.x2 && y >= bounds.y1 && y < bounds.y2;
  }
  // Float pixel (x, y); the caller checks contains() and that depth is real.
  float* pixel(int x, int y) const {
    return reinterpret_cast<float*>(static_cast<char*>(data) + (y - bounds.y1) * row_bytes) +
           static_cast<std::ptrdiff_t>(components) * (x - bounds.x1);
  }
};

// Owns a fetched image handle and releases it (clipReleaseImage) when it goes.
class Image {
 public:
  Image() = default;
  explicit Image(OfxPropertySetHandle handle);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  explicit operator bool() const { return handle_ != nullptr; }
  const PixelView& view() const { return view_; }
  std::string unique_id() const;

 private:
  void release() noexcept;
  OfxPropertySetHandle handle_ = nullptr;
  PixelView view_;
};

}  // namespace mien::ofx
