// Retime DTW (§4): the edit's target expressions β'_t, then the dynamic time warping map
// t -> j onto the shot's own expressions, as one retime sidecar.
#pragma once

#include "mien/dtw.hpp"
#include "mien/expression_edit.hpp"
#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/retime_sidecar.hpp"

namespace mien {

// The sidecar's fit_file and fit_checksum are left for the caller, who knows the file.
RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const DtwOptions& dtw = {});

}  // namespace mien
