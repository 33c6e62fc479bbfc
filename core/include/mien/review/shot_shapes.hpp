// The 3D faces a shot's sidecars describe, for pictures of a fit or an edit (`mien model
// render --fit`, the paper's Fig. 6 and Fig. 8 margins): the face the fit found at a frame,
// s(β_t, γ) of Eq. 1, and the face an edit asks that frame to show, s(β'_t, γ').
#pragma once

#include <Eigen/Core>
#include <string>

#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien {

// s(β_t, γ), 3 × N (cm). Throws mien::Error naming `fit_path` when the fit was made with
// another model, and the frame too when the fit does not hold it.
Eigen::Matrix3Xd fitted_face(const FaceModel& model, const FitSidecar& fit, int frame,
                             const std::string& fit_path);

// Refuses a retime sidecar made with another model than `model`, naming `retime_path`.
void check_retime_matches_model(const RetimeSidecar& retime, const FaceModel& model,
                                const std::string& retime_path);

// s(β'_t, γ'), 3 × N (cm). Throws mien::Error naming `retime_path` when the retime sidecar
// was made with another model, and the frame too when it has no such output frame.
Eigen::Matrix3Xd edited_face(const FaceModel& model, const RetimeSidecar& retime, int frame,
                             const std::string& retime_path);

}  // namespace mien
