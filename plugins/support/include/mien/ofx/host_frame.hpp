// The frame a host renders and how a sidecar's coordinates land on it.
//
// The specification states regions of definition in canonical coordinates, so a frame's size
// in pixels is its region times the render scale (divided by the pixel aspect in x). Not every
// host follows it: MLT's melt states the region in pixels at the render scale, so at a preview
// scale of 0.5 that rule would give a frame a quarter of its size. The images a host hands over
// are the check: a Source image larger than the region at the render scale cannot be inside it,
// so that host's region is taken as pixels.
//
// The sidecars record the full-resolution frame their coordinates refer to (`image_size`). A
// host may render the shot at another size (melt scales a 360 × 288 plate to a 720 × 576
// profile): the coordinates are scaled by the ratio when the aspect is the same, and refused,
// naming both sizes, when it is not (a different shot, or a crop).
#pragma once

#include <string>

#include "mien/ofx/clip.hpp"
#include "mien/ofx/image.hpp"

namespace mien::ofx {

struct HostFrame {
  int width = 0, height = 0;  // pixels at the render scale
  OfxPointD render_scale{1.0, 1.0};
  double pixel_aspect = 1.0;
  // The frame at render scale 1, in pixels (not canonical units).
  double full_width() const { return width / render_scale.x; }
  double full_height() const { return height / render_scale.y; }
};

// The frame of `source` at `time`, checked against `image` (one of its images at that render
// scale).
HostFrame host_frame(const Clip& source, const Image& image, double time, OfxPointD render_scale);

// What multiplies full-resolution sidecar coordinates (a frame of `image_width` × `image_height`
// pixels) to put them on `frame` at render scale 1: 1 when the sizes agree (within a pixel),
// their ratio when only the size differs. Throws mien::Error naming `sidecar` and both sizes
// when the aspects differ by more than 1%. A sidecar that records no size (0) is taken as is.
double sidecar_to_frame_scale(const HostFrame& frame, int image_width, int image_height,
                              const std::string& sidecar);

}  // namespace mien::ofx
