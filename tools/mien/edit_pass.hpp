// `mien edit`'s flow and blend in one pass (issue 28, item 4): each frame's expression flow
// is rendered in memory and blended at once, so no flow file is written and read back, and
// the source frame t is read once for both. The frames are those `mien flow` then `mien blend`
// write, bit for bit (the flow files hold float32, so a file round trip changes nothing).
#pragma once

#include "edit_review.hpp"
#include "pipeline_jobs.hpp"

namespace mien::cli {

// Renders `flow`'s frames and blends them as `blend` says (blend.flow is not read). With
// `keep_flow`, also writes the flow frames to flow.out, as `mien flow` does. Everything is
// checked before the first frame is written, as the two commands check it. Returns the face's
// box of every frame whose flow it rendered: those the edit changes, and `boxes_wanted` (the
// previews' frames) even where the edit leaves them alone.
FaceBoxes run_flow_and_blend_pass(const FlowJob& flow, const BlendJob& blend, bool keep_flow,
                                  const std::vector<int>& boxes_wanted);

}  // namespace mien::cli
