#include "mien/ofx/core_view.hpp"

#include <algorithm>

#include "mien/base/error.hpp"

namespace mien::ofx {

Rect to_core_rect(const OfxRectI& rect, int frame_height) {
  return {rect.x1, frame_height - rect.y2, rect.x2 - rect.x1, rect.y2 - rect.y1};
}

ImageView to_core_view(const PixelView& image, int frame_height) {
  if (image.depth != BitDepth::real) throw Error({}, "only float images are supported");
  const int rows = image.bounds.y2 - image.bounds.y1;
  ImageView view;
  view.bounds = to_core_rect(image.bounds, frame_height);
  view.channels = image.components;
  view.row_stride = -image.row_bytes;
  view.data = rows > 0 ? static_cast<float*>(static_cast<void*>(static_cast<char*>(image.data) +
                                                                 (rows - 1) * image.row_bytes))
                       : nullptr;
  return view;
}

mien::Image to_core_image(const PixelView& image, int frame_width, int frame_height) {
  const ImageView from = to_core_view(image, frame_height);
  mien::Image out;
  out.display_window = {0, 0, frame_width, frame_height};
  out.data_window = from.bounds;
  static const char* const kNames[] = {"R", "G", "B", "A"};
  if (from.channels == 1) out.channels = {"Y"};
  else
    for (int c = 0; c < std::min(from.channels, 4); ++c) out.channels.push_back(kNames[c]);
  out.file_pixel_type = PixelType::float32;
  out.pixels.resize(out.value_count());
  const int channels = out.channel_count();
  for (int y = 0; y < from.bounds.height; ++y) {
    const float* row = from.pixel(from.bounds.x, from.bounds.y + y);
    for (int x = 0; x < from.bounds.width; ++x)
      for (int c = 0; c < channels; ++c) out.at(x, y, c) = row[x * from.channels + c];
  }
  return out;
}

}  // namespace mien::ofx
