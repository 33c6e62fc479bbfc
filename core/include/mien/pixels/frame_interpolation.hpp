// A source frame between two (docs/retime.md): the smooth retime shows source position
// s = k + f, so the face it copies is I_k and I_{k+1} interpolated by bidirectional optical
// flow. DIS (mien/pixels/background_flow.hpp) from I_k to I_{k+1} and back gives F01 and F10; the flow
// from the in-between frame to either is approximated from them as in Jiang et al., "Super
// SloMo" (CVPR 2018), assuming the motion is linear over one frame:
//     F_f0 = −(1 − f) f F01 + f² F10,    F_f1 = (1 − f)² F01 − f (1 − f) F10,
// and the two warped frames are mixed with weights (1 − f) v0 and f v1, where v is how well
// the pixel's flow there agrees with the flow back (exp(−(e / kConsistencyPx)²), e the
// forward-backward mismatch in pixels): a pixel one frame hides (an occlusion) comes from
// the frame that shows it. f = 0 gives I_k bit for bit.
#pragma once

#include "mien/image/image_view.hpp"
#include "mien/pixels/background_flow.hpp"

namespace mien {

constexpr double kConsistencyPx = 1.5;

// The flows between the two frames over their common pixels, computed once per pair and
// independent of the region rendered, so that any tiling gives the whole frame's pixels.
struct FrameInterpolationPlan {
  FlowField forward;   // F01: pixel p of I_k looks like p + F01(p) of I_{k+1}
  FlowField backward;  // F10
};

FrameInterpolationPlan plan_frame_interpolation(const ConstImageView& before,
                                                const ConstImageView& after,
                                                DisPreset preset = DisPreset::medium);

// Writes the frame `after_weight` (f, in [0, 1]) of the way from `before` to `after` over
// `roi` into `out`: every channel of the views (the same count in all three), premultiplied
// values interpolated as they are. `roi` must lie inside the plan's bounds.
void render_interpolated_frame(const ConstImageView& before, const ConstImageView& after,
                               double after_weight, const FrameInterpolationPlan& plan,
                               const ImageView& out, const Rect& roi);

}  // namespace mien
