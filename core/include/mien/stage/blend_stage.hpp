// The blend stage as `mien blend` and the Boundary Blend node run it (§4): for one output
// frame, its edited pixels from frame t, the image at s(t) and frame t's expression flow,
// planned once per frame and rendered over any region. The stage fixes what both front ends
// must agree on: which channels are warped (R, G, B and A lead, as OpenImageIO and OFX order
// them; the rest are frame t's), that s(t) = t means no background flow, and which inputs a
// kept plan may be reused for. Which frames the edit leaves alone is the edit's decision
// (EditFrames::leaves_alone, recorded in each flow image): such a frame never reaches here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mien/base/frame_cache.hpp"
#include "mien/base/row_bands.hpp"
#include "mien/image/image_view.hpp"
#include "mien/pixels/boundary_blend.hpp"

namespace mien {

// One output frame's inputs. The views must not alias the output; every call for one frame
// must see the same pixels (the whole frame), so that its tiles give the pixels of the whole.
struct BlendStageFrame {
  ConstImageView target;     // I_t
  ConstImageView source;     // the image at s(t); not read when `same_frame`
  bool same_frame = false;   // s(t) = t
  ConstImageView face_flow;  // frame t's expression flow (R, G, matte in A)
  // How many leading channels are warped (1 to 4); the others are I_t's.
  int warped_channels = 4;
};

// The leading channels to warp of an image with these channel names: R, G, B and A when A
// follows B, else R, G, B. Throws mien::Error naming `path` and `frame` when the first three
// are not R, G, B.
int blend_warped_channels(const std::vector<std::string>& channels, const std::string& path,
                          int frame);

// Names the inputs a frame's plan was made from, so that a kept plan is reused only for the
// same pixels. `inputs` names them (frame, render scale, the images' unique identifiers and
// whatever they were made from); `owner` is kept alive with the plan, for objects whose
// addresses `inputs` names (so that an address cannot be reused by another object while the
// plan is kept). An empty `inputs`: the inputs cannot be named, and the plan is not kept.
struct BlendPlanKey {
  std::string inputs;
  std::shared_ptr<const void> owner;
};

class BoundaryBlendStage {
 public:
  // Keeps the plans of the last `kept_plans` frames rendered with a key (a host renders a
  // frame in tiles, each a call), whatever options they were made with.
  explicit BoundaryBlendStage(size_t kept_plans = 0) : plans_(kept_plans) {}

  // The frame's plan: the kept one for the same key and options, or planned now (its
  // per-pixel parts in `bands`). Throws mien::Error naming an option out of its range.
  std::shared_ptr<const BlendPlan> plan(const BlendStageFrame& frame,
                                        const BoundaryBlendOptions& options,
                                        const BlendPlanKey& key = {}, const RowBands& bands = {});

  // Frame t's edited pixels over `roi` of `out` (the channels of `frame.target`), planned as
  // plan() plans; the plan's per-pixel parts and then the rows in `bands` (one band when
  // empty). Returns the plan, for the seam measure.
  std::shared_ptr<const BlendPlan> render(const BlendStageFrame& frame,
                                          const BoundaryBlendOptions& options, const ImageView& out,
                                          const Rect& roi, const BlendPlanKey& key = {},
                                          const RowBands& bands = {});

  // The seam measure of docs/blend.md over the frame rendered with `plan`.
  static double seam_ratio(const BlendStageFrame& frame, const BlendPlan& plan,
                           const ConstImageView& edited);

  // How many plans were computed for a key, to be kept (for tests and diagnostics).
  int plans_computed() const { return plans_.computed(); }

 private:
  struct KeptPlan {
    std::shared_ptr<const void> owner;
    BlendPlan plan;
  };
  FrameCache<KeptPlan> plans_;
};

}  // namespace mien
