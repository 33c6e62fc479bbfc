#include "mien/review/zoomed_region.hpp"

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/image/srgb.hpp"
#include "mien/image/warp.hpp"

namespace mien {
namespace {

std::string describe(const Rect& r) {
  return std::to_string(r.width) + "x" + std::to_string(r.height) + " at (" + std::to_string(r.x) +
         ", " + std::to_string(r.y) + ")";
}

}  // namespace

ImageView ZoomedRegion::view() {
  ImageView v = view_of(image);
  v.bounds = {region.x * zoom, region.y * zoom, region.width * zoom, region.height * zoom};
  return v;
}

ZoomedRegion zoom_region(const Image& frame, const Rect& region, int zoom) {
  const Rect window = window_in_image_coordinates(frame);
  if (zoom < 1 || zoom > 16) throw Error({{}, {}, "zoom"}, "must be 1 to 16");
  if (is_empty(region) || !contains(window, region))
    throw Error({{}, {}, "region"}, "region " + describe(region) +
                                        " is not inside the frame's pixels " + describe(window));
  const int r = channel_index(frame, "R"), g = channel_index(frame, "G"),
            b = channel_index(frame, "B");
  if (r != 0 || g != 1 || b != 2) throw Error({{}, {}, "channels"}, "needs R, G, B first");
  ZoomedRegion out;
  out.region = region;
  out.zoom = zoom;
  out.image.data_window =
      out.image.display_window = {0, 0, region.width * zoom, region.height * zoom};
  out.image.channels = {"R", "G", "B", "A"};
  out.image.pixels.resize(out.image.value_count());
  const ConstImageView source = view_of(frame);
  for (int y = 0; y < out.image.data_window.height; ++y)
    for (int x = 0; x < out.image.data_window.width; ++x) {
      float rgb[3];
      // The centre of output pixel (x, y), in the frame's image coordinates.
      sample_bicubic(source, region.x + (x + 0.5) / zoom, region.y + (y + 0.5) / zoom, 3, rgb);
      for (int c = 0; c < 3; ++c) out.image.at(x, y, c) = rgb[c];
      out.image.at(x, y, 3) = 1;
    }
  return out;
}

Image display_encoded(const Image& linear) {
  Image out;
  out.data_window = linear.data_window;
  out.display_window = linear.display_window;
  out.channels = {"R", "G", "B"};
  out.file_pixel_type = PixelType::uint8;
  out.pixels.resize(out.value_count());
  for (int y = 0; y < out.data_window.height; ++y)
    for (int x = 0; x < out.data_window.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.at(x, y, c) = static_cast<float>(srgb_encode(linear.at(x, y, c)));
  return out;
}

}  // namespace mien
