// Boundary Blend (§4, Fig. 4): the edited frame t from the source frame j = map(t), the
// face flow of frame t (expression_flow.hpp) and frame t itself.
//
//   inside the face matte   sample I_j through the face flow F;
//   around the face         sample I_j through the background flow B (background_flow.hpp),
//                           plus a correction C that Moving Least Squares (mls.hpp)
//                           interpolates from the face outline, where it is F − B, so that
//                           both sides of the outline move the same way; C fades to 0 over
//                           `correction_reach`. The same correction is the head-contour
//                           warp of Fig. 4: with j = t the background flow is 0 and C carries
//                           the new jaw and cheek outline (target mesh against source mesh,
//                           both at R_t) outward, so the neck and collar follow a jaw that
//                           drops or rises;
//   composite               the warped I_j over I_t through the head matte: 1 over the face
//                           and the correction's reach, then feathered to 0. Outside it the
//                           output is I_t bit for bit.
//
// Sampling is Catmull-Rom bicubic, clamped to the range of the four nearest pixels so that
// it cannot ring past the source's values (HDR highlights stay positive, no dark halos). Channels are warped
// as they are, so premultiplied alpha stays premultiplied.
//
// Everything that depends on the whole face (the work region, the background flow, the
// distance to the face, the MLS field) is planned once per frame and independent of the
// region of interest, so any tiling of a frame gives the pixels of the whole.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/background_flow.hpp"
#include "mien/image_view.hpp"
#include "mien/mls.hpp"

namespace mien {

struct BoundaryBlendOptions {
  DisPreset dis_preset = DisPreset::medium;
  MlsVariant mls_variant = MlsVariant::rigid;  // keeps the surroundings from shearing
  // MLS is exact at the corners of this grid (pixels of the full-resolution frame) and
  // bilinear between: the correction is smooth, and 8 px keeps its cost a few ms at 1080p.
  int mls_grid_step = 8;
  int max_control_points = 160;  // along the face outline, evenly spaced
  // Distances in units of the face's size (the square root of its matte's area), so that a
  // shot at any resolution blends alike: the correction fades to 0 over `correction_reach`
  // from the face outline, then the head matte feathers to I_t over `feather`.
  double correction_reach = 0.35;
  double feather = 0.15;
  int warped_channels = 4;  // the leading channels (R, G, B, A) are warped; the rest are I_t's
};

// One output frame's images. The views must not alias the output.
struct BlendFrame {
  ConstImageView target;     // I_t: covers the work region and the ROI
  ConstImageView source;     // I_j: covers the work region
  bool same_frame = false;   // j == t: the background flow is exactly 0 and not computed
  ConstImageView face_flow;  // frame t's expression flow (R, G, matte in A); covers the face
};

// What the blend of one frame needs beyond its pixels, computed once for all of its tiles.
struct BlendPlan {
  Rect work;            // the pixels that may differ from I_t; empty: the frame is I_t
  double face_size = 0;  // sqrt of the face matte's area, pixels
  double reach_px = 0, feather_px = 0;
  std::vector<float> distance;  // per pixel of `work`: distance to the face matte, pixels
  FlowField background;         // B over `work` (zero when same_frame)
  Eigen::Matrix2Xd control_points;     // on the face outline, image coordinates
  Eigen::Matrix2Xd control_correction;  // F − B there
  std::vector<Eigen::Vector2f> correction;  // C per pixel of `work`, faded with distance

  // The head matte at a pixel (0 outside `work`).
  float head_matte(int x, int y) const;
};

BlendPlan plan_boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options = {});

// Writes the edited pixels of `roi` into `out` (same channels as frame.target).
void render_boundary_blend(const BlendFrame& frame, const BlendPlan& plan,
                           const BoundaryBlendOptions& options, const ImageView& out,
                           const Rect& roi);

// Plan and render in one call.
void boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options,
                    const ImageView& out, const Rect& roi);

// Copies `roi` of `from` into `out` value for value: the frames an edit leaves alone.
void copy_pixels(const ConstImageView& from, const ImageView& out, const Rect& roi);

}  // namespace mien
