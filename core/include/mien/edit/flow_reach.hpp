// Where the expression flow from frame t itself can produce the target β'_t, so that the
// retime need not take another source frame there (docs/retime.md, "Source frames only where
// the flow cannot reach"). Two things the flow cannot do:
//   - stretch the face further than its maximal warp (§5.4): the residual expression change
//     at some landmark vertex, at frame t's pose, beyond `max_residual_cm`;
//   - show an interior frame t lacks: the target opens the mouth (the inner lips' gap) wider
//     than frame t by more than `opening_tolerance_cm` — teeth or tongue the flow would have
//     to invent from lips —, or an eye (the lids' gap) by more than `eye_opening_tolerance_cm`:
//     an open eye stretched a little still shows its own iris (a smile's squint undone), an
//     eye opened from a blink shows an eyeball frame t does not have.
// Closing a mouth or an eye, and moving it within the limit, the flow does from frame t.
#pragma once

#include <string>
#include <vector>

#include "mien/edit/expression_edit.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"

namespace mien {

struct FlowReachOptions {
  // Two thirds of the flow's own roll-off length (ExpressionFlowOptions::max_residual_cm,
  // 1.5 cm): a residual of 1 cm keeps 95.6 % of its length there, so the target is reached.
  double max_residual_cm = 1.0;
  // How much wider than frame t's the target's mouth may open: 1.5 mm of lip gap shows the
  // teeth's edge, less is stretched lip.
  double opening_tolerance_cm = 0.15;
  // And an eye: a third of an open eye's lid gap (about 0.9 cm on the model). Undoing a
  // smile's squint opens franck's eyes by up to 0.26 cm, which the flow does from frame t; a
  // blink is nearly 0 cm, and opening it takes another frame.
  double eye_opening_tolerance_cm = 0.3;

  // Throws mien::Error naming the field: each finite and from 0 to 100 cm.
  void validate() const;
};

// The face's openings, cm on the model's face (iBUG-68 landmark vertices): the inner lips'
// gap (points 61–63 against 67–65) and the wider eye's lid gap (37, 38 against 41, 40 and
// 43, 44 against 47, 46), each the mean of the pairs' distances.
struct FaceOpenings {
  double mouth_cm = 0;
  double eye_cm = 0;
};
FaceOpenings face_openings(const Eigen::Matrix3Xd& landmarks68);

struct FrameReach {
  bool reachable = true;
  double residual_cm = 0;       // the largest residual at a landmark vertex, at frame t's pose
  double mouth_opening_cm = 0;  // target's inner-lip gap minus frame t's (positive: wider)
  double eye_opening_cm = 0;    // likewise for the eyes
  // Why not, for reports: "" when reachable, else e.g. "residual 1.32 cm" or "mouth +0.41 cm".
  std::string reason() const;
};

// Whether the flow from any source position reaches any frame's target: the fit's and the
// edit's landmark vertices, kept per frame, so that a retime can ask it for every cell of its
// search (a few hundred flops each).
class FlowReachTable {
 public:
  FlowReachTable(const FaceModel& model, const FitSidecar& fit, const EditedShot& edited,
                 const FlowReachOptions& options = {});
  int frames() const { return static_cast<int>(source_.size()); }
  // The flow from source position `before` + `after_weight` (indices into the fit's frames;
  // between two frames their landmark vertices interpolated, as the interpolated face's fit
  // is) to frame t's target, at frame t's pose.
  FrameReach reach(int t, int before, double after_weight) const;

 private:
  FlowReachOptions options_;
  std::vector<Eigen::Matrix3Xd> source_, target_;  // 3 × 68 landmark vertices per frame, cm
  std::vector<Eigen::Matrix3d> rotation_;          // R_t
};

// One per frame of the fit, from the fit's β_t, γ, poses and the edit's targets: the flow
// from frame t itself.
std::vector<FrameReach> flow_reach(const FaceModel& model, const FitSidecar& fit,
                                   const EditedShot& edited, const FlowReachOptions& options = {});

}  // namespace mien
