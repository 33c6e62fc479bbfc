#include "mien/stage/fit_stage.hpp"

#include <cmath>

#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien {

FitSummary summarize_fit(const std::vector<FitFrame>& frames) {
  FitSummary summary;
  double squared = 0;
  for (const FitFrame& frame : frames) {
    if (frame.pose_interpolated) {
      ++summary.interpolated;
      continue;
    }
    squared += frame.residual_px * frame.residual_px;
    ++summary.observed;
  }
  summary.reprojection_rms_px = summary.observed ? std::sqrt(squared / summary.observed) : 0.0;
  return summary;
}

FitStageResult fit_landmarks_file(const FaceModel& model, const std::string& model_label,
                                  const std::string& landmarks_path, const FitOptions& options,
                                  const Progress& progress, SmoothingMode smoothing,
                                  const SmoothingSearchOptions& search) {
  options.validate();
  if (smoothing == SmoothingMode::automatic) search.validate();
  const FileReference landmarks = reference_to(landmarks_path);
  return fit_landmark_track(model, model_label, read_landmark_track(landmarks_path), landmarks,
                            options, progress, smoothing, search);
}

FitStageResult fit_landmark_track(const FaceModel& model, const std::string& model_label,
                                  const LandmarkTrack& track, const FileReference& landmarks,
                                  const FitOptions& options, const Progress& progress,
                                  SmoothingMode smoothing, const SmoothingSearchOptions& search) {
  options.validate();
  if (smoothing == SmoothingMode::automatic) search.validate();
  const std::string& landmarks_path = landmarks.path;
  FitStageResult out;
  FitOptions fitted = options;
  try {
    if (smoothing == SmoothingMode::automatic) {
      out.smoothing = choose_smoothing(model, track, options, search, progress);
      if (out.smoothing->cancelled) {
        out.result.termination = FitTermination::cancelled;
        out.result.stop_reason = "cancelled while choosing the smoothing";
        return out;
      }
      fitted.lambda_velocity = out.smoothing->lambda_velocity;
      fitted.lambda_acceleration = out.smoothing->lambda_acceleration;
    }
    // A search over the whole shot leaves the chosen λ's solution (without its held-out
    // points): the final fit starts there rather than from the mean face.
    out.result = out.smoothing && out.smoothing->whole_shot
                     ? fit_shot_from(model, track, fitted, out.smoothing->whole_shot_fit, progress)
                     : fit_shot(model, track, fitted, progress);
  } catch (const Error& error) {
    if (!error.context().file.empty()) throw;
    throw Error({landmarks_path, error.context().frame, error.context().field}, error.message());
  }
  if (out.smoothing) out.smoothing->whole_shot_fit = {};  // served its purpose; large
  out.sidecar = to_sidecar(out.result, model, track, fitted);
  if (out.smoothing) out.sidecar.options["smoothing"] = smoothing_record(*out.smoothing, search);
  const std::string name = model.name();
  out.sidecar.model.name = name.empty() ? model_label : name;
  out.sidecar.landmarks = landmarks;
  out.summary = summarize_fit(out.result.frames);
  return out;
}

void require_usable_fit(const FitSidecar& fit, const std::string& fit_path, const FaceModel& model) {
  check_fit_matches_model(fit, model, fit_path);
  require_fresh_fit(fit, fit_path);
}

void require_fresh_fit(const FitSidecar& fit, const std::string& fit_path) {
  require_fresh(fit.landmarks, fit_path, "landmarks.checksum",
                "the landmarks were tracked again since the fit; fit again (mien fit, Fit Face)");
}

}  // namespace mien
