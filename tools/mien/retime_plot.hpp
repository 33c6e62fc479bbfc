// `mien retime --plot retime.png`: the paper's Fig. 5 for a retime — the strength of the edited
// components in β_t (source), β'_t (target) and β_map(t) (the retimed faces) over the frames,
// and the DTW map over the distance matrix, both over the edited range plus a margin, with
// frame numbers on the axes.
#pragma once

#include <string>

#include "mien/expression_edit.hpp"
#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/retime_sidecar.hpp"

namespace mien::cli {

// Frames shown beyond each end of the edited range (clipped to the shot).
constexpr int kRetimePlotMargin = 20;

void write_retime_plot(const std::string& path, const FaceModel& model, const FitSidecar& fit,
                       const RetimeSidecar& retime, const EditSpec& spec);

}  // namespace mien::cli
