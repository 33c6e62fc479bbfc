// The joint fit on real footage, where there is no ground truth for the face but two facts
// hold: the person is a plausible face (a draw from ICT's identity space, whose coordinates
// are N(0, 1) per mode), and the same person in two sections of one clip is one identity.
// Franck frames 1-150 and 151-300 (dlib track), the default model and fit options.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "mien/fit/fit.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/model/model_file.hpp"
#include "mien/stage/track_stage.hpp"
#include "mien/track/landmark_tracker.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

const FaceModel& default_model() {
  static const FaceModel model = read_face_model(test::model_path("default").string());
  return model;
}

const LandmarkTrack& franck_track() {
  static const LandmarkTrack track = [] {
    const FrameSequence franck((test::data_cache() / "footage/franck/franck.####.exr").string());
    std::vector<int> frames(300);
    for (int f = 0; f < 300; ++f) frames[f] = f + 1;
    return track_sequence(franck, frames, {});
  }();
  return track;
}

LandmarkTrack section(const LandmarkTrack& track, int first, int last) {
  LandmarkTrack part = track;
  part.frames.clear();
  for (const LandmarkFrame& frame : track.frames)
    if (frame.frame >= first && frame.frame <= last) part.frames.push_back(frame);
  return part;
}

// ‖γ − γ̄‖² over the free modes: ICT's coordinates are whitened, so for a plausible face this
// is a χ² draw with I − 1 = 50 degrees of freedom (mean 50, 99.9 % below 87).
double squared_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).tail(a.size() - 1).squaredNorm();
}

struct Sections {
  Eigen::VectorXd first, second;  // γ of frames 1-150 and 151-300
};

Sections fit_sections(double landmark_bias_px) {
  FitOptions options = default_fit_options(FitMethod::joint);
  options.landmark_bias_px = landmark_bias_px;
  Sections s;
  s.first = fit_shot(default_model(), section(franck_track(), 1, 150), options).gamma;
  s.second = fit_shot(default_model(), section(franck_track(), 151, 300), options).gamma;
  const Eigen::VectorXd& mean = default_model().mean_identity();
  std::printf("σ_b %.2f px: |γ - mean|² %.1f and %.1f, between the sections %.1f\n",
              landmark_bias_px, squared_distance(s.first, mean), squared_distance(s.second, mean),
              squared_distance(s.first, s.second));
  return s;
}

TEST(RealShotFitTest, IdentityIsAPlausibleFaceAndOneAcrossSections) {
  const Sections s = fit_sections(default_fit_options(FitMethod::joint).landmark_bias_px);
  const Eigen::VectorXd& mean = default_model().mean_identity();
  // Measured 150 and 112 (at σ_b = 0, the prior of earlier versions: 2,126 and 1,756, a face
  // with bulging brow and ears, docs/fitting.md). Above the χ² bound of 87 still: the fit
  // keeps what 68 landmarks tell it of this face; 4× the prior's mean would be a caricature.
  EXPECT_LE(squared_distance(s.first, mean), 200);
  EXPECT_LE(squared_distance(s.second, mean), 200);
  // Two random ICT faces lie 100 apart on average (2 × 50). Measured 56 (σ_b = 0: 1,660, the
  // two sections fitted as two very different people).
  EXPECT_LE(squared_distance(s.first, s.second), 100);
}

TEST(RealShotFitTest, WithoutTheSystematicErrorTheIdentityAbsorbsIt) {
  // The cause, kept visible: the identity prior not counting the shot's length lets 150
  // frames of one tracker's systematic error pull γ to 40 times the prior's mean distance.
  const Sections s = fit_sections(0);
  EXPECT_GT(squared_distance(s.first, default_model().mean_identity()), 1000);
  EXPECT_GT(squared_distance(s.first, s.second), 1000);
}

// Issue 15: every long real shot stopped at the 20-iteration cap, jaw landmarks re-matching in
// almost every iteration. With the contours settled after 12 iterations the fit converges
// under the cap, to an energy within a fraction of a percent of re-matching to the end.
TEST(RealShotFitTest, ConvergesWithinTheDefaultCapNearTheFullyRematchedMinimum) {
  const LandmarkTrack& track = franck_track();  // 300 frames
  const FitResult settled = fit_shot(default_model(), track, default_fit_options(FitMethod::joint));
  FitOptions rematched_options = default_fit_options(FitMethod::joint);
  rematched_options.contour_settle_iterations = 0;
  rematched_options.max_iterations = 100;
  const FitResult rematched = fit_shot(default_model(), track, rematched_options);
  const double e_settled = settled.energies.back().total, e_rematched = rematched.energies.back().total;
  std::printf("settled: %d iterations, E %.1f (%s); re-matched to the end: %d iterations, E %.1f\n",
              settled.iterations, e_settled, fit_termination_name(settled.termination),
              rematched.iterations, e_rematched);
  EXPECT_NE(settled.termination, FitTermination::iteration_cap);  // measured 15 iterations
  EXPECT_GT(rematched.iterations, 20);                           // measured 31
  EXPECT_LE(e_settled, 1.01 * e_rematched);                     // measured +0.23 %
}

}  // namespace
}  // namespace mien
