// Retime DTW (§4): the edit's target expressions β'_t, then the dynamic time warping map
// t -> j onto the shot's own expressions, as one retime sidecar.
#pragma once

#include "mien/dtw.hpp"
#include "mien/expression_edit.hpp"
#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/retime_sidecar.hpp"

namespace mien {

struct RetimeOptions {
  RetimeOptions(const DtwOptions& dtw = {}) : dtw(dtw) {}  // NOLINT: a DtwOptions is enough
  DtwOptions dtw;
  // With magnitude edits of named components: DTW distances count the part of β − β' that lies
  // in the span of those components' expression deltas this many times (1: plain ‖β' − β‖),
  // so that the chosen faces match the edited expression first and the rest second
  // (docs/retime.md: on franck and cap12 smile edits it cuts the RMS of the retimed minus the
  // target strength to about 40 % of the plain distance's).
  double component_weight = 10;

  // Throws mien::Error naming the option (component_weight 0 to 1e6, and dtw.validate()).
  void validate() const;
};

// The sidecar's fit_file and fit_checksum are left for the caller, who knows the file.
// Frames whose landmarks were lost (pose_interpolated) are never source frames (dtw.excluded
// is set from the fit); the map is pinned to the shot's ends, so a lost first or last frame
// is refused with mien::Error naming it. `edited`, when given, receives the targets and the
// neutral frames the edits used.
RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const RetimeOptions& options = {}, EditedShot* edited = nullptr);

}  // namespace mien
