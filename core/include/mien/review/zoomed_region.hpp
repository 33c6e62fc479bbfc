// A region of a frame enlarged for figures and review overlays (the paper's Fig. 2 and Fig. 9
// draw meshes and landmarks over a face that is 110 px wide in franck's 360 × 288 frames):
// the region's pixels resampled `zoom` times by the warps' bicubic (exact at pixel centres),
// with a view whose bounds are the region × zoom, so an overlay drawing image coordinates
// scaled by `zoom` (OverlayTransform) lands on the right pixels.
#pragma once

#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"

namespace mien {

struct ZoomedRegion {
  Image image;  // R, G, B, A (alpha 1): the frame's linear values, data window from (0, 0)
  Rect region;  // of the frame, image coordinates
  int zoom = 1;
  // The image's pixels addressed as image coordinates × zoom.
  ImageView view();
};

// Throws mien::Error when `region` is empty or not inside the frame's data window, or the
// zoom is not 1 to 16; the frame needs R, G, B.
ZoomedRegion zoom_region(const Image& frame, const Rect& region, int zoom);

// The image display-encoded (sRGB curve, IEC 61966-2-1, clamped) and marked 8-bit for
// writing, R, G, B only: what a review PNG shows.
Image display_encoded(const Image& linear);

}  // namespace mien
