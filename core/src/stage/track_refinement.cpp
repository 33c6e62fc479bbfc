// Re-prediction of the frames the joint fit says drifted (mien/track/fit_guided_track.hpp): the
// predictor started from the box of the fit's landmarks instead of the drifted points.
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/stage/fit_stage.hpp"
#include "mien/stage/track_refinement.hpp"
#include "mien/track/fit_guided_track.hpp"

namespace mien {
namespace {

double mean_residual(const Eigen::Matrix2Xd& points, const Eigen::Matrix2Xd& predicted,
                     double pixel_aspect) {
  Eigen::Matrix2Xd difference = points - predicted;
  difference.row(0) *= pixel_aspect;
  return difference.colwise().norm().mean();
}

}  // namespace

LandmarkTrack refine_track(const LandmarkTrack& track, const FitSidecar& fit,
                           const FaceModel& model, const FrameReader& read_frame,
                           const TrackerOptions& options, RefineReport* report) {
  const TrackResiduals residuals = track_residuals(model, track, fit);
  LandmarkTrack out = with_fit_confidence(track, residuals);
  RefineReport r;
  std::optional<LandmarkTracker> tracker;  // loaded only when a frame needs it
  double before = 0, after = 0;
  for (LandmarkFrame& frame : out.frames) {
    const FrameResiduals* f = residuals.find(frame.frame);
    if (!f || !needs_reprediction(*f, track.point_count)) continue;
    r.flagged.push_back(frame.frame);
    const double old_residual = mean_residual(frame.points, f->predicted, track.pixel_aspect);
    before += old_residual;
    if (track.point_count != 68) {  // the predictor places 68 points; a 66-point track keeps its
      after += old_residual;        // own, with their low confidence
      continue;
    }
    if (!tracker) tracker.emplace(options);
    const LandmarkFrame again = tracker->predict_from(read_frame(frame.frame), frame.frame,
                                                      f->predicted);
    const double new_residual = mean_residual(again.points, f->predicted, track.pixel_aspect);
    if (again.points.cols() != frame.points.cols() || !(new_residual < old_residual)) {
      after += old_residual;
      continue;
    }
    after += new_residual;
    r.repredicted.push_back(frame.frame);
    Eigen::Matrix2Xd difference = again.points - f->predicted;
    difference.row(0) *= track.pixel_aspect;
    frame.points = again.points;
    frame.confidence =
        residual_confidence(difference.colwise().norm().transpose(), residuals.sigma_px);
    frame.face_confidence = again.face_confidence;
    frame.state = again.state;
  }
  if (!r.flagged.empty()) {
    r.mean_residual_before = before / static_cast<double>(r.flagged.size());
    r.mean_residual_after = after / static_cast<double>(r.flagged.size());
  }
  out.refinement = TrackRefinement{{}, {}, residuals.sigma_px, r.repredicted};
  if (report) *report = r;
  return out;
}

LandmarkTrack refine_track_with_fit(const FrameSequence& sequence, const std::string& track_path,
                                    const FitSidecar& fit, const std::string& fit_path,
                                    const FaceModel& model, const TrackerOptions& options,
                                    RefineReport* report) {
  const FileReference track_reference = reference_to(track_path);
  require_fit_of_track(fit, fit_path, track_reference);
  check_fit_matches_model(fit, model, fit_path);
  const LandmarkTrack track = read_landmark_track(track_path);
  const auto read_frame = [&](int number) {
    try {
      return read_image(sequence.path(number));
    } catch (const Error& error) {
      throw Error({error.context().file, number, error.context().field}, error.message());
    }
  };
  LandmarkTrack out;
  try {
    out = refine_track(track, fit, model, read_frame, options, report);
  } catch (const Error& error) {
    if (!error.context().file.empty()) throw;
    throw Error({fit_path, error.context().frame, error.context().field}, error.message());
  }
  out.refinement->fit = reference_to(fit_path);
  out.refinement->landmarks = track_reference;
  return out;
}

}  // namespace mien
