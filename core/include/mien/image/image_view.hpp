// Non-owning views of interleaved float pixels, the way the pixel stages (expression flow,
// boundary blend) see images: a pointer, the pixel rectangle the memory covers, a row
// stride in bytes and a channel count. An OFX host hands over its own memory with rows
// bottom-up (a negative stride from the top row makes them top-down), a tile of a frame,
// or a chunk; an `Image` read from disk converts to a view without a copy. The stages take
// a region of interest (`roi`) as OpenImageIO's ImageBufAlgo does: they compute exactly the
// pixels of the ROI, and any tiling of a frame gives the pixels of the whole.
//
// Coordinates: pixel (x, y) of a view is in image coordinates (mien/image/image_coordinates.hpp) of
// the full-resolution frame, so `bounds` is where the memory sits in the frame, and
// pixel (x, y) covers [x, x+1) × [y, y+1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "mien/image/image.hpp"

namespace mien {

// True when `inner` lies inside `outer` (an empty `inner` lies anywhere).
inline bool contains(const Rect& outer, const Rect& inner) {
  if (inner.width <= 0 || inner.height <= 0) return true;
  return inner.x >= outer.x && inner.y >= outer.y &&
         inner.x + inner.width <= outer.x + outer.width &&
         inner.y + inner.height <= outer.y + outer.height;
}

inline Rect intersect(const Rect& a, const Rect& b) {
  const int x0 = a.x > b.x ? a.x : b.x, y0 = a.y > b.y ? a.y : b.y;
  const int x1 = (a.x + a.width < b.x + b.width) ? a.x + a.width : b.x + b.width;
  const int y1 = (a.y + a.height < b.y + b.height) ? a.y + a.height : b.y + b.height;
  if (x1 <= x0 || y1 <= y0) return {x0, y0, 0, 0};
  return {x0, y0, x1 - x0, y1 - y0};
}

inline bool is_empty(const Rect& r) { return r.width <= 0 || r.height <= 0; }

template <typename Pixel>
struct BasicImageView {
  Pixel* data = nullptr;          // the first value of pixel (bounds.x, bounds.y)
  Rect bounds;                    // the pixels the memory holds, in image coordinates
  std::ptrdiff_t row_stride = 0;  // bytes from pixel (x, y) to (x, y + 1); may be negative
  int channels = 0;               // interleaved values per pixel

  bool empty() const { return data == nullptr || is_empty(bounds); }
  // The values of pixel (x, y); (x, y) must lie inside `bounds`.
  Pixel* pixel(int x, int y) const {
    using Byte = std::conditional_t<std::is_const_v<Pixel>, const std::uint8_t, std::uint8_t>;
    Byte* row = reinterpret_cast<Byte*>(data) + (y - bounds.y) * row_stride;
    return reinterpret_cast<Pixel*>(row) + static_cast<std::ptrdiff_t>(x - bounds.x) * channels;
  }
  // Implicit: a writable view can always be read.
  operator BasicImageView<const Pixel>() const { return {data, bounds, row_stride, channels}; }
};

using ImageView = BasicImageView<float>;
using ConstImageView = BasicImageView<const float>;

// An image's data window in image coordinates: relative to its display window's corner.
inline Rect window_in_image_coordinates(const Image& image) {
  return {image.data_window.x - image.display_window.x, image.data_window.y - image.display_window.y,
          image.data_window.width, image.data_window.height};
}

// The view of an owning image: its data window, rows top-down.
inline ImageView view_of(Image& image) {
  return {image.pixels.data(), window_in_image_coordinates(image),
          static_cast<std::ptrdiff_t>(image.data_window.width) * image.channel_count() *
              static_cast<std::ptrdiff_t>(sizeof(float)),
          image.channel_count()};
}
inline ConstImageView view_of(const Image& image) {
  return {image.pixels.data(), window_in_image_coordinates(image),
          static_cast<std::ptrdiff_t>(image.data_window.width) * image.channel_count() *
              static_cast<std::ptrdiff_t>(sizeof(float)),
          image.channel_count()};
}

// The index of a channel by name, or -1.
inline int channel_index(const Image& image, const std::string& name) {
  for (int c = 0; c < image.channel_count(); ++c)
    if (image.channels[c] == name) return c;
  return -1;
}

}  // namespace mien
