// OFX images as core's image views. OFX pixel coordinates have y up from the bottom of the
// frame; core's image coordinates (image_coordinates.hpp) have y down from the top. Row r of
// core's view is OFX row (frame_height − 1 − r): the view starts at the image's top row and
// steps down with a negative stride, so no pixel is copied.
#pragma once

#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"
#include "mien/ofx/image.hpp"

namespace mien::ofx {

// `frame_height`: the frame's height in pixels at the image's render scale (the region of
// definition's top edge, in pixels). Throws mien::Error unless the image is float.
ImageView to_core_view(const PixelView& image, int frame_height);

// A copy of `image` as core's owning Image (what whole-frame analyses such as the tracker
// take): display window frame_width × frame_height, the image's pixels in their place, as
// float (linear, the OFX convention for float images: PixelEncoding::linear).
mien::Image to_core_image(const PixelView& image, int frame_width, int frame_height);

// An OFX pixel rectangle (y up) as core's rectangle (y down) in the same frame.
Rect to_core_rect(const OfxRectI& rect, int frame_height);

}  // namespace mien::ofx
