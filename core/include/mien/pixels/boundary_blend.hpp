// Boundary Blend (§4, Fig. 4): the edited frame t from the source frame j = map(t), the
// face flow of frame t (mien/pixels/expression_flow.hpp) and frame t itself. §4: the face warped from
// I_j is copied into I_t, and "the background should also be warped, so that both sides of
// the face boundary move the same way".
//
//   the face       I_j sampled through the face flow F;
//   around it      frame t's own pixels, warped by a correction C so that they meet the face
//                  along its outline: a point b of the outline shows I_j(b + F(b)), which is
//                  I_t(b + F(b) − B(b)) with B the background flow from t to j
//                  (mien/pixels/background_flow.hpp), so C(b) = F(b) − B(b). Moving Least Squares
//                  (mien/pixels/mls.hpp) interpolates C from the outline and it fades to 0 over
//                  `correction_reach`. With j = t, B = 0 and C carries the new jaw and
//                  cheek outline (target mesh against source mesh, both at R_t) outward:
//                  that is the head-contour warp of Fig. 4, the neck and collar following a
//                  jaw that drops or rises;
//   composite      the face over its surroundings through the face matte feathered inward
//                  over `feather`; beyond the correction's reach the output is I_t bit for bit.
//
// So frame t's hair, ears and background stay frame t's (never a ghost of frame j's), and the
// background flow matters only along the face's outline. Sampling is Catmull-Rom bicubic
// clamped to the four nearest pixels (mien/image/warp.hpp). Channels are warped as they are, so
// premultiplied alpha stays premultiplied; channels past `warped_channels` are frame t's.
//
// Everything that depends on the whole face (the work region, the background flow, the
// distances to the outline, the MLS field) is planned once per frame and independent of the
// region of interest, so any tiling of a frame gives the pixels of the whole.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/base/option_table.hpp"
#include "mien/image/image_view.hpp"
#include "mien/pixels/background_flow.hpp"
#include "mien/pixels/mls.hpp"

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
  // outside the face outline; the face fades into its surroundings over `feather` inside it.
  double correction_reach = 0.35;
  double feather = 0.06;
  int warped_channels = 4;  // the leading channels (R, G, B, A) are warped; the rest are I_t's
  // From another source frame (j ≠ t), align the face flow's landing points in I_j with the
  // image: the fitted poses of frames t and j each carry their own error of a pixel or so, and
  // copying a face through their difference makes it jitter from frame to frame (franck, a
  // constant 2-frame offset: 1.89 × the source's frame-to-frame difference). The plan fits, by
  // iteratively reweighted least squares, the affine map that takes where the mesh says each
  // face pixel lands in I_j to where the background flow (DIS, t -> j) finds it, and the face
  // is sampled through it. Robust weights drop the mouth and eyes, where the expressions
  // differ. Only an affine map: a finer field (tried: normalized convolution of what remains)
  // also pulls the edited mouth back toward frame t's (franck α 0.4 through the paper's map:
  // re-fitted gain 0.33 became 0.46), since the image flow knows nothing of the edit.
  bool align_face_to_image = true;

  // Throws mien::Error naming the option outside its range (boundary_blend_option_table(), and
  // at least one control point, 1 to 8 warped channels).
  void validate() const;
};

// The options a user sets, each described once: `mien blend`'s flags and the Boundary Blend
// node's parameters come from it.
const OptionTable<BoundaryBlendOptions>& boundary_blend_option_table();

// One output frame's images. The views must not alias the output. For the tiles of a frame
// to give the pixels of the whole, every call must see the same input pixels: the whole
// frame, as a node gets by asking for its inputs' whole region of definition.
struct BlendFrame {
  ConstImageView target;     // I_t
  ConstImageView source;     // I_j (the same view as `target` when j = t)
  bool same_frame = false;   // j == t: the background flow is exactly 0 and not computed
  ConstImageView face_flow;  // frame t's expression flow (R, G, matte in A)
};

// What the blend of one frame needs beyond its pixels, computed once for all of its tiles.
struct BlendPlan {
  Rect work;             // the pixels that may differ from I_t; empty: the frame is I_t
  double face_size = 0;  // sqrt of the face matte's area, pixels
  double reach_px = 0, feather_px = 0;
  std::vector<float> outside_distance;  // per pixel of `work`: to the face (0 inside), pixels
  std::vector<float> inside_distance;   // per pixel of `work`: to the face's outside (0 outside)
  FlowField background;                 // B over `work` (zero when same_frame)
  Eigen::Matrix2Xd control_points;      // on the face outline, image coordinates
  Eigen::Matrix2Xd control_correction;  // F − B there
  std::vector<Eigen::Vector2f> correction;  // C per pixel of `work`, faded with distance
  // The face's landing point in I_j is A · (p + F(p), 1) (align_face_to_image; identity when
  // j = t or when the fit finds too little agreement).
  Eigen::Matrix<double, 2, 3> face_alignment = Eigen::Matrix<double, 2, 3>::Identity();
  // Where pixel (x, y) of the face samples I_j, in image coordinates.
  Eigen::Vector2d face_source_point(const ConstImageView& face_flow, int x, int y) const;

  // How much of pixel (x, y) is the face warped from I_j: 0 outside the face, rising over
  // `feather_px` inside its outline to 1.
  float face_weight(int x, int y) const;
  // True where the output is I_t bit for bit: no face and no correction.
  bool leaves_alone(int x, int y) const;
};

// The plan; its per-pixel parts (the MLS field's grid, the correction) in `bands`, the same
// plan for any bands.
BlendPlan plan_boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options = {},
                              const RowBands& bands = {});

// Writes the edited pixels of `roi` into `out` (same channels as frame.target).
void render_boundary_blend(const BlendFrame& frame, const BlendPlan& plan,
                           const BoundaryBlendOptions& options, const ImageView& out,
                           const Rect& roi);

// Plan and render in one call.
void boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options,
                    const ImageView& out, const Rect& roi);

// The seam measure of docs/blend.md: the luma gradient energy Σ|∇L|² (central differences,
// L = Rec. 709 luma of the first three channels) over the seam band — pixels within 2 px of
// where the face weight lies strictly between 0.02 and 0.98, where the face from I_j meets
// frame t's own pixels — of the edited frame, divided by the same sum over the same band of
// frame t. Above 1: the edit added edges there (a visible seam); well below 1: it blurred
// the band. 1 when the band is empty.
double seam_gradient_ratio(const BlendFrame& frame, const BlendPlan& plan, const ConstImageView& edited);

// Copies `roi` of `from` into `out` value for value: the frames an edit leaves alone.
void copy_pixels(const ConstImageView& from, const ImageView& out, const Rect& roi);

}  // namespace mien
