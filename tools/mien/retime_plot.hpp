// `mien retime --plot retime.png`: the paper's Fig. 5 for a retime — the strength of the edited
// components in β_t (source), β'_t (target) and β_s(t) (the retimed faces) over the frames,
// and the source position s(t) over the distance matrix, both over the edited range plus a margin, with
// frame numbers on the axes.
#pragma once

#include <string>

#include "mien/edit/expression_edit.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien::cli {

// Frames shown beyond each end of the edited range (clipped to the shot).
constexpr int kRetimePlotMargin = 20;

// With `refit` (a fit of the edited frames, `mien edit --check`), its strength too: the closed
// loop, which follows the target when the edit works.
void write_retime_plot(const std::string& path, const FaceModel& model, const FitSidecar& fit,
                       const RetimeSidecar& retime, const EditSpec& spec, const FitSidecar* refit = nullptr);

}  // namespace mien::cli
