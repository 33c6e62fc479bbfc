// The one bundle, Mien.ofx.bundle, holding the five nodes in the pipeline's order. One binary
// for all five means one copy of core in a host's process: one model cache (the 231 MB default
// model is read once for Fit Face, Retime DTW and Expression Flow together, not once per node)
// and one set of process-wide caches. A node is added here by one line.
#include "nodes.hpp"

MIEN_OFX_BUNDLE(mien::ofx::track_landmarks_definition, mien::ofx::fit_face_definition,
                mien::ofx::retime_dtw_definition, mien::ofx::expression_flow_definition,
                mien::ofx::boundary_blend_definition)
