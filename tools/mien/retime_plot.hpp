// `mien retime --plot retime.png`: the paper's Fig. 5 for a retime — the smile strength of
// β_t (source) and β'_t (target) over the frames, and the DTW map over the distance matrix.
#pragma once

#include <string>

#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/retime_sidecar.hpp"

namespace mien::cli {

void write_retime_plot(const std::string& path, const FaceModel& model, const FitSidecar& fit,
                       const RetimeSidecar& retime);

}  // namespace mien::cli
