// The fit stage as `mien fit` and the Fit Face node run it: a landmark track file in, the fit
// sidecar out with its provenance (model, landmarks file and checksum) and a summary filled
// in, so neither caller computes any of it itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mien/base/provenance.hpp"
#include "mien/fit/fit.hpp"
#include "mien/fit/smoothing.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"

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
  // With SmoothingMode::automatic: the search and its choice (the fit used the chosen λ1, λ2,
  // and the sidecar's options record both). Empty otherwise.
  std::optional<SmoothingChoice> smoothing;
};

// Reads the track at `landmarks_path` and fits it; the fit's refusals of the track (gaps, no
// landmarks, points outside the frame) name that file. `model_label` stands for the model in
// the sidecar when the model's metadata has no name (usually its path).
// SmoothingMode::automatic first chooses λ1, λ2 by choose_smoothing (the options' pair is the
// one it scales), then fits the whole shot with them; `progress` then runs twice, once over
// the search's iterations and once over the fit's. Cancelled in the search: the result's
// termination is `cancelled` and nothing was fitted.
FitStageResult fit_landmarks_file(const FaceModel& model, const std::string& model_label,
                                  const std::string& landmarks_path, const FitOptions& options,
                                  const Progress& progress = {},
                                  SmoothingMode smoothing = SmoothingMode::given,
                                  const SmoothingSearchOptions& search = {});

// The same for a track already read from the file `landmarks` refers to: its path names it in
// errors, and path and checksum are the sidecar's provenance.
FitStageResult fit_landmark_track(const FaceModel& model, const std::string& model_label,
                                  const LandmarkTrack& track, const FileReference& landmarks,
                                  const FitOptions& options, const Progress& progress = {},
                                  SmoothingMode smoothing = SmoothingMode::given,
                                  const SmoothingSearchOptions& search = {});

// Before a fit sidecar is used: made with `model`, and not stale (its landmarks file, where
// it can be found, is still the one fitted; mien/base/provenance.hpp). Errors name `fit_path`.
void require_usable_fit(const FitSidecar& fit, const std::string& fit_path, const FaceModel& model);
// The staleness half of it, for consumers without the model (the blend).
void require_fresh_fit(const FitSidecar& fit, const std::string& fit_path);

}  // namespace mien
