#include "mien/ofx/core_view.hpp"

#include "mien/error.hpp"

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

}  // namespace mien::ofx
