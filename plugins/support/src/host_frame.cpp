#include "mien/ofx/host_frame.hpp"

#include <cmath>

#include "mien/base/error.hpp"

namespace mien::ofx {

HostFrame host_frame(const Clip& source, const Image& image, double time, OfxPointD render_scale) {
  HostFrame frame;
  frame.render_scale = render_scale;
  frame.pixel_aspect = image ? image.view().pixel_aspect : source.pixel_aspect();
  if (!(frame.pixel_aspect > 0)) frame.pixel_aspect = 1.0;
  const OfxRectD rod = source.region_of_definition(time);
  const double canonical_width = (rod.x2 - rod.x1) / frame.pixel_aspect;
  const double canonical_height = rod.y2 - rod.y1;
  frame.width = static_cast<int>(std::lround(canonical_width * render_scale.x));
  frame.height = static_cast<int>(std::lround(canonical_height * render_scale.y));
  if (image) {
    const OfxRectI& b = image.view().bounds;
    // Larger than the region at this scale: the host stated the region in pixels (melt).
    if (b.x2 - b.x1 > frame.width + 1 || b.y2 - b.y1 > frame.height + 1) {
      frame.width = static_cast<int>(std::lround(canonical_width));
      frame.height = static_cast<int>(std::lround(canonical_height));
    }
  }
  return frame;
}

double sidecar_to_frame_scale(const HostFrame& frame, int image_width, int image_height,
                              const std::string& sidecar) {
  if (image_width <= 0 || image_height <= 0 || frame.width <= 0 || frame.height <= 0) return 1.0;
  const double width = frame.full_width(), height = frame.full_height();
  if (std::abs(width - image_width) <= 1.0 && std::abs(height - image_height) <= 1.0) return 1.0;
  const double sx = width / image_width, sy = height / image_height;
  if (std::abs(sx / sy - 1.0) > 0.01) {
    auto size = [](double w, double h) {
      return std::to_string(std::lround(w)) + " x " + std::to_string(std::lround(h));
    };
    throw Error({sidecar, {}, "image_size"},
                "made on " + size(image_width, image_height) + " frames, but the host's frame is " +
                    size(width, height) +
                    " (another aspect: another shot or a crop, not a rescale)");
  }
  return sx;
}

}  // namespace mien::ofx
