// `mien overlay`'s drawing: one frame's fit over the footage, for the paper's Fig. 2 and
// Fig. 9 — the fitted mesh's camera-facing edges (grey), each landmark's fitted vertex
// (blue) joined to its tracked point (red: the residual), and the jaw landmarks' contour
// matches (orange): the nearest projected vertex of their side's jaw-line chain (§3.1.2, the
// fit's default `chain` rule) at the fitted pose.
//
// A stand-in drawn with OpenCV until core's fit overlay (draw_fit_overlay) is on main; the
// contour matches are found again here at the final pose, which is where the fit's last
// re-matching left them unless its last joint step moved the pose.
#pragma once

#include <opencv2/core.hpp>

#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/image_view.hpp"
#include "mien/landmark_track.hpp"

namespace mien::cli {

// Draws on `canvas` (8-bit BGR, display-encoded) showing `region` of the frame `zoom` times
// enlarged. `tracked` may be null or lost (the mesh and the projections only).
void draw_fit_review(cv::Mat& canvas, const Rect& region, int zoom, const FaceModel& model,
                     const FitSidecar& fit, const FitFrame& frame, const LandmarkFrame* tracked);

}  // namespace mien::cli
