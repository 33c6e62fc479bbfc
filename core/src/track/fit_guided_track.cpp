// Residual confidence of tracked points against the joint fit (mien/track/fit_guided_track.hpp).
#include "mien/track/fit_guided_track.hpp"

#include <algorithm>
#include <cmath>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/pose.hpp"

namespace mien {
namespace {

// The median of the Rayleigh distribution of unit σ, √(2 ln 2): the median distance of a 2D
// point with Gaussian noise σ per axis from its truth is 1.1774 σ.
constexpr double kRayleighMedian = 1.1774100225154747;

// The jaw is two regions, one per side with the chin in both: the drift seen on franck's
// turns is the far side's alone (1133: 11 of 17 jaw points below 0.3, the whole jaw's mean
// 0.33, the far side's far below), and the near side's good points would hide it.
constexpr ibug68::Range kRegions[] = {{ibug68::kJawRight.first, ibug68::kChin},
                                      {ibug68::kChin, ibug68::kJawLeft.last},
                                      ibug68::kBrows,
                                      ibug68::kNose,
                                      ibug68::kEyes,
                                      ibug68::kMouth};
constexpr const char* kRegionNames[] = {"jaw (right side)", "jaw (left side)", "brows",
                                        "nose",             "eyes",            "mouth"};

const FitFrame* fitted_frame(const FitSidecar& fit, int frame) {
  if (frame < fit.first_frame || frame > fit.last_frame) return nullptr;
  const FitFrame& f = fit.frames[static_cast<size_t>(frame - fit.first_frame)];
  return f.frame == frame && !f.pose_interpolated ? &f : nullptr;
}

}  // namespace

Eigen::Matrix2Xd fit_landmarks(const FaceModel& model, const FitSidecar& fit,
                               const FitFrame& frame) {
  if (frame.landmark_vertices.empty())
    throw Error({{}, frame.frame, "landmark_vertices"},
                "the fit sidecar does not say which vertex each landmark was matched to (written "
                "before the field existed); fit again");
  return project(frame.pose, model.vertices(frame.beta, fit.gamma, frame.landmark_vertices));
}

const FrameResiduals* TrackResiduals::find(int frame) const {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame,
                                   [](const FrameResiduals& f, int n) { return f.frame < n; });
  return it != frames.end() && it->frame == frame ? &*it : nullptr;
}

double fit_noise_scale(const FitSidecar& fit, const std::vector<double>& residuals) {
  double sigma = 1.0;
  if (fit.options.contains("landmark_sigma_px") && fit.options["landmark_sigma_px"].is_number())
    sigma = fit.options["landmark_sigma_px"].get<double>();
  if (residuals.empty()) return sigma;
  std::vector<double> r = residuals;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return std::max(sigma, r[r.size() / 2] / kRayleighMedian);
}

Eigen::VectorXd residual_confidence(const Eigen::VectorXd& r, double sigma_px) {
  return (-(r.array() / (3.0 * sigma_px)).square()).exp().matrix();
}

TrackResiduals track_residuals(const FaceModel& model, const LandmarkTrack& track,
                               const FitSidecar& fit, double sigma_px) {
  if (fit.image_width != track.image_width || fit.image_height != track.image_height)
    throw Error({{}, {}, "image_size"},
                "the fit is of " + std::to_string(fit.image_width) + "x" +
                    std::to_string(fit.image_height) + " frames, the track of " +
                    std::to_string(track.image_width) + "x" + std::to_string(track.image_height));
  TrackResiduals out;
  std::vector<double> weighted;  // residuals of the points the fit weighed, for σ
  for (const LandmarkFrame& frame : track.frames) {
    if (frame.points.cols() == 0) continue;
    const FitFrame* fitted = fitted_frame(fit, frame.frame);
    if (!fitted) continue;
    if (static_cast<int>(fitted->landmark_vertices.size()) != frame.points.cols())
      throw Error({{}, frame.frame, "landmark_vertices"},
                  "the fit matched " + std::to_string(fitted->landmark_vertices.size()) +
                      " landmarks, the track has " + std::to_string(frame.points.cols()));
    FrameResiduals f;
    f.frame = frame.frame;
    f.predicted = fit_landmarks(model, fit, *fitted);
    Eigen::Matrix2Xd difference = frame.points - f.predicted;
    difference.row(0) *= track.pixel_aspect;  // square pixels, as the fit's σ
    f.residual = difference.colwise().norm().transpose();
    for (Eigen::Index k = 0; k < f.residual.size(); ++k)
      if (!frame.confidence || (*frame.confidence)(k) > 0) weighted.push_back(f.residual(k));
    out.frames.push_back(std::move(f));
  }
  out.sigma_px = sigma_px > 0 ? sigma_px : fit_noise_scale(fit, weighted);
  for (FrameResiduals& f : out.frames) f.confidence = residual_confidence(f.residual, out.sigma_px);
  return out;
}

LandmarkTrack with_fit_confidence(const LandmarkTrack& track, const TrackResiduals& residuals) {
  LandmarkTrack out = track;
  for (LandmarkFrame& frame : out.frames) {
    const FrameResiduals* r = residuals.find(frame.frame);
    if (!r) continue;
    frame.confidence = frame.confidence.value_or(Eigen::VectorXd::Ones(frame.points.cols()))
                           .cwiseProduct(r->confidence);
  }
  return out;
}

std::vector<double> region_confidences(const Eigen::VectorXd& confidence, int point_count) {
  std::vector<double> means;
  for (const ibug68::Range& region : kRegions) {
    double sum = 0;
    int count = 0;
    for (int k = region.first; k <= region.last; ++k)
      if (const int i = ibug68::track_index(k, point_count); i >= 0 && i < confidence.size())
        sum += confidence(i), ++count;
    means.push_back(count ? sum / count : 1.0);
  }
  return means;
}

const char* region_name(size_t region) {
  return region < std::size(kRegionNames) ? kRegionNames[region] : "?";
}

bool needs_reprediction(const FrameResiduals& frame, int point_count) {
  const std::vector<double> means = region_confidences(frame.confidence, point_count);
  return std::any_of(means.begin(), means.end(),
                     [](double m) { return m < kRepredictConfidence; });
}

void require_fit_of_track(const FitSidecar& fit, const std::string& fit_path,
                          const FileReference& track) {
  if (fit.landmarks.checksum != track.checksum)
    throw Error(
        {fit_path, {}, "landmarks.checksum"},
        "the fit was made from " + fit.landmarks.path + " (crc32 " + hex32(fit.landmarks.checksum) +
            "), not from " + track.path +
            " (its bytes differ): refine a track only with its own fit (mien fit --landmarks " +
            track.path + ")");
}

}  // namespace mien
