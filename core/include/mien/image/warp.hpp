// Backward warping: output pixel p takes the source's value at p + displacement(p), by
// Catmull-Rom bicubic interpolation clamped to the range of the four nearest pixels (no
// ringing past the source's values, so HDR highlights stay positive and there are no dark
// halos). An exact pixel centre returns that pixel's values unchanged. The source's
// neighbourhood is clamped to its pixels; non-finite source values read as 0.
#pragma once

#include "mien/image/image_view.hpp"

namespace mien {

// The first `channels` (at most 8) values at point (x, y) in image coordinates.
void sample_bicubic(const ConstImageView& source, double x, double y, int channels, float* out);

// The face alone, warped through a flow image (R, G = displacement, A = matte): where the
// matte is above 0 the output holds the first `channels` source channels sampled through the
// flow, elsewhere 0. The Expression Flow node's optional warped-face output, and Fig. 6.
void warp_through_flow(const ConstImageView& source, const ConstImageView& flow, int channels,
                       const ImageView& out, const Rect& roi);

}  // namespace mien
