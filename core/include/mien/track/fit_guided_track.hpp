// Tracking guided by the joint fit (the paper's §6: the fit, one identity for the shot and
// smooth expressions, "can make the tracker more robust"). The tracker's own confidence is
// the predictor's self-consistency, which does not see a point that drifted consistently (a
// far-side jaw point sitting out in the background at full confidence); the fit does.
//
// Residual confidence: per tracked point, r = the distance (square pixels) between the point
// and the fit's projection of the vertex that point was matched to in that frame (for jaw
// points the contour vertex the fit chose, FitFrame::landmark_vertices);
//     c_fit = exp(-(r / 3σ)²)
// with σ the fit's noise scale (below): a point at the Huber width 3σ keeps e⁻¹ of its
// confidence, one 3× as far 1e-4. Re-fitting with the confidences multiplied by c_fit takes
// drifted points out of the fit (their weight is group weight × confidence, fit/fit.cpp).
//
// Re-prediction (refine_track_with_fit, which needs the frames): a frame where one facial
// region's (jaw, brows, eyes, nose, mouth) mean c_fit is below 0.3 is predicted again by the
// shape predictor (the jaw counts as two regions, one per side: drift is the far side's)
// from the box of the fit's projected landmarks, and the new answer is kept
// when it agrees better with the fit (lower mean residual); its points get c_fit too.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "mien/base/provenance.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace mien {

// A region whose mean c_fit is below this is predicted again.
constexpr double kRepredictConfidence = 0.3;

// The fit's landmarks of one frame in the frame's own pixels: the vertex each landmark was
// matched to, of the shot's identity and the frame's expression, projected by its pose.
// Throws mien::Error naming the frame when the sidecar has no landmark_vertices for it
// (written before the field existed).
Eigen::Matrix2Xd fit_landmarks(const FaceModel& model, const FitSidecar& fit,
                               const FitFrame& frame);

struct FrameResiduals {
  int frame = 0;
  Eigen::Matrix2Xd predicted;  // fit_landmarks, frame pixels
  Eigen::VectorXd residual;    // per point, square pixels
  Eigen::VectorXd confidence;  // c_fit per point
};

struct TrackResiduals {
  double sigma_px = 0;  // σ used
  // One per track frame with points and a fitted (not interpolated) frame of the fit.
  std::vector<FrameResiduals> frames;
  const FrameResiduals* find(int frame) const;
};

// The fit's noise scale: the larger of the σ the fit was run with (options.landmark_sigma_px,
// 1 when absent) and the robust spread of the residuals themselves (their median over every
// weighted point of every fitted frame / 1.1774, the median of a Rayleigh distribution of
// unit σ). The first keeps a fit to clean data from calling sub-pixel differences drift, the
// second lets a shot with coarse landmarks (franck, upsampled 2×) keep its ordinary points.
double fit_noise_scale(const FitSidecar& fit, const std::vector<double>& residuals);

// The residuals of `track` against `fit` (which must span the track's frames); `sigma_px` 0:
// fit_noise_scale. Throws mien::Error when the point counts or frame sizes differ.
TrackResiduals track_residuals(const FaceModel& model, const LandmarkTrack& track,
                               const FitSidecar& fit, double sigma_px = 0);

// c_fit for residuals `r` (square pixels) at noise scale σ.
Eigen::VectorXd residual_confidence(const Eigen::VectorXd& r, double sigma_px);

// `track` with every point's confidence (1 when absent) multiplied by its c_fit; frames
// without residuals (lost, or outside the fit) unchanged.
LandmarkTrack with_fit_confidence(const LandmarkTrack& track, const TrackResiduals& residuals);

// Mean c_fit of each facial region (the jaw's right side 0-8 and left side 8-16, brows, nose,
// eyes, mouth, in that order) of a frame
// of a 68- or 66-point track; the name of each with region_name.
std::vector<double> region_confidences(const Eigen::VectorXd& confidence, int point_count);
const char* region_name(size_t region);
// Whether any region's mean c_fit is below kRepredictConfidence.
bool needs_reprediction(const FrameResiduals& frame, int point_count);

// Refuses a fit made from another track than the one at `track` (its checksum), naming both
// files: refining with it would grade one track against another's fit.
void require_fit_of_track(const FitSidecar& fit, const std::string& fit_path,
                          const FileReference& track);

struct RefineReport {
  std::vector<int> flagged;      // frames with a region below kRepredictConfidence
  std::vector<int> repredicted;  // of those, the frames whose new prediction was kept
  double mean_residual_before = 0, mean_residual_after = 0;  // over the flagged frames, px
};

// The frame of a number, for the re-prediction (a sequence's file, or a frame in memory).
using FrameReader = std::function<Image(int frame)>;

// Re-weighting and re-prediction of `track` with its fit (no provenance checked or recorded:
// refine_track_with_fit, mien/stage/track_refinement.hpp, does both).
LandmarkTrack refine_track(const LandmarkTrack& track, const FitSidecar& fit,
                           const FaceModel& model, const FrameReader& read_frame,
                           const TrackerOptions& options, RefineReport* report = nullptr);

}  // namespace mien
