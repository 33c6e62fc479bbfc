// The fit stage as `mien fit` and the Fit Face node run it: a landmark track file in, the fit
// sidecar out with its provenance (model, landmarks file and checksum) and a summary filled
// in, so neither caller computes any of it itself.
#pragma once

#include <string>
#include <vector>

#include "mien/face_model.hpp"
#include "mien/fit.hpp"
#include "mien/fit_sidecar.hpp"

namespace mien {

struct FitSummary {
  int observed = 0;      // frames fitted to their landmarks
  int interpolated = 0;  // frames without landmarks (pose interpolated)
  double reprojection_rms_px = 0;  // over the observed frames' RMS residuals
};
FitSummary summarize_fit(const std::vector<FitFrame>& frames);

struct FitStageResult {
  FitResult result;
  FitSidecar sidecar;  // ready to write
  FitSummary summary;
};

// Reads the track at `landmarks_path` and fits it; the fit's refusals of the track (gaps, no
// landmarks, points outside the frame) name that file. `model_label` stands for the model in
// the sidecar when the model's metadata has no name (usually its path).
FitStageResult fit_landmarks_file(const FaceModel& model, const std::string& model_label,
                                  const std::string& landmarks_path, const FitOptions& options,
                                  const FitProgress& progress = {});

// Before a fit sidecar is used: made with `model`, and not stale (its landmarks file, where
// it can be found, is still the one fitted; provenance.hpp). Errors name `fit_path`.
void require_usable_fit(const FitSidecar& fit, const std::string& fit_path, const FaceModel& model);
// The staleness half of it, for consumers without the model (the blend).
void require_fresh_fit(const FitSidecar& fit, const std::string& fit_path);

}  // namespace mien
