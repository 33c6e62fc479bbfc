// Residual confidence from the joint fit (fit_guided_track.hpp) on a synthetic shot whose
// truth is known: a few jaw points pushed 8 px out into the "background" on some frames,
// as franck's far-side jaw drifts on his turns.
#include "mien/track/fit_guided_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mien/base/error.hpp"
#include "mien/fit/fit.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/model_file.hpp"
#include "mien/model/pose.hpp"
#include "mien/stage/fit_stage.hpp"
#include "mien/stage/track_refinement.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

const FaceModel& exact_model() {
  static const FaceModel model = read_face_model(test::model_path("additive50").string());
  return model;
}

// Frames (indices) and jaw points (iBUG) pushed out; the points are the subject's right side,
// the far side on the shot's turns.
const std::set<int> kDriftFrames = {15, 16, 17, 40, 41};
const std::set<int> kDriftPoints = {2, 3, 4, 5};
constexpr double kDriftPx = 8.0;

bool drifted(size_t t, int k) { return kDriftFrames.count(static_cast<int>(t)) && kDriftPoints.count(k); }

struct DriftShot {
  test::SyntheticShot shot;
  LandmarkTrack track;  // shot.track with the drift
};

DriftShot make_drift_shot() {
  test::SyntheticShotOptions options;
  options.frames = 60;
  options.noise_px = 0.2;  // the sub-pixel noise of a well-tracked face
  DriftShot d{test::make_synthetic_shot(exact_model(), options), {}};
  d.track = d.shot.track;
  for (size_t t = 0; t < d.track.frames.size(); ++t) {
    Eigen::Matrix2Xd& points = d.track.frames[t].points;
    const Eigen::Vector2d centre = points.rowwise().mean();
    for (int k : kDriftPoints)
      if (drifted(t, k)) points.col(k) += kDriftPx * (points.col(k) - centre).normalized();
  }
  return d;
}

FitSidecar fit_of(const LandmarkTrack& track, FitResult* result = nullptr) {
  // The exact model's shot: its noise is independent per frame, so σ_b = 0 (fit_test.cpp,
  // exact_shot_options; at the default 0.5 px the undrifted points' lowest c_fit is 0.89).
  FitOptions options = default_fit_options(FitMethod::joint);
  options.landmark_bias_px = 0;
  FitResult fit = fit_shot(exact_model(), track, options);
  FitSidecar sidecar = to_sidecar(fit, exact_model(), track, options);
  if (result) *result = std::move(fit);
  return sidecar;
}

// RMS over the jaw points of the drifted frames between the fitted face's and the truth's
// noise-free landmarks (the truth's vertices, projected with each: where the jaw really is,
// whatever contour vertex a drifted point was matched to).
double drifted_jaw_error(const test::SyntheticShot& shot, const FitSidecar& fit) {
  double sum = 0;
  int count = 0;
  for (int t : kDriftFrames) {
    const FitFrame& f = fit.frames[t];
    const Eigen::Matrix2Xd fitted =
        project(f.pose, exact_model().vertices(f.beta, fit.gamma, shot.landmark_vertices));
    for (int k = ibug68::kJaw.first; k <= ibug68::kJaw.last; ++k)
      sum += (fitted.col(k) - shot.clean[t].col(k)).squaredNorm(), ++count;
  }
  return std::sqrt(sum / count);
}

// The confidences after one round of feedback: fitted, re-weighted by c_fit, fitted again,
// and the track's residuals against that re-fit (the first fit is pulled a little toward
// the drifted points, by up to 1.8 px at their neighbours; the re-fit no longer is).
TEST(FitGuidedTrack, DriftedPointsLoseConfidenceOthersKeepIt) {
  const DriftShot d = make_drift_shot();
  const FitSidecar first = fit_of(d.track);
  const TrackResiduals round1 = track_residuals(exact_model(), d.track, first);
  const FitSidecar fit = fit_of(with_fit_confidence(d.track, round1));
  const TrackResiduals residuals = track_residuals(exact_model(), d.track, fit);
  EXPECT_NEAR(residuals.sigma_px, 1.0, 1e-12);  // the fit's σ: the noise is below it
  ASSERT_EQ(residuals.frames.size(), d.track.frames.size());
  double lowest_kept = 1, highest_drifted = 0;
  for (size_t t = 0; t < residuals.frames.size(); ++t)
    for (int k = 0; k < 68; ++k) {
      const double c = residuals.frames[t].confidence(k);
      if (drifted(t, k))
        highest_drifted = std::max(highest_drifted, c);
      else
        lowest_kept = std::min(lowest_kept, c);
    }
  std::printf("c_fit after one re-fit: drifted points at most %.4f, the others at least %.4f\n",
              highest_drifted, lowest_kept);
  EXPECT_LT(highest_drifted, 0.3);
  EXPECT_GT(lowest_kept, 0.9);

  // The track's confidences are multiplied (absent ones count as 1).
  const LandmarkTrack weighted = with_fit_confidence(d.track, residuals);
  ASSERT_TRUE(weighted.frames[15].confidence);
  EXPECT_DOUBLE_EQ((*weighted.frames[15].confidence)(3), residuals.frames[15].confidence(3));
}

TEST(FitGuidedTrack, RefitWithResidualConfidenceFollowsTheTruth) {
  const DriftShot d = make_drift_shot();
  const FitSidecar fit = fit_of(d.track);
  const double before = drifted_jaw_error(d.shot, fit);
  const LandmarkTrack weighted =
      with_fit_confidence(d.track, track_residuals(exact_model(), d.track, fit));
  const double after = drifted_jaw_error(d.shot, fit_of(weighted));
  const double clean = drifted_jaw_error(d.shot, fit_of(d.shot.track));  // without the drift
  std::printf("jaw RMS on the drifted frames: fit %.3f px, re-fit %.3f px (no drift: %.3f px)\n",
              before, after, clean);
  EXPECT_LT(after, 0.8 * before);
  EXPECT_LT(after, clean + 0.05);
}

TEST(FitGuidedTrack, RegionsBelowTheThresholdAskForReprediction) {
  Eigen::VectorXd c = Eigen::VectorXd::Ones(68);
  FrameResiduals frame;
  frame.confidence = c;
  EXPECT_FALSE(needs_reprediction(frame, 68));
  frame.confidence.segment(48, 20).setConstant(0.25);  // the mouth: mean 0.25
  EXPECT_TRUE(needs_reprediction(frame, 68));
  const std::vector<double> means = region_confidences(frame.confidence, 68);
  EXPECT_STREQ(region_name(5), "mouth");
  EXPECT_DOUBLE_EQ(means[5], 0.25);
  EXPECT_DOUBLE_EQ(means[0], 1.0);
  // One side of the jaw (points 0-7 of the right side and the chin 8) drifted alone.
  frame.confidence.setOnes();
  frame.confidence.head(8).setZero();
  EXPECT_TRUE(needs_reprediction(frame, 68));
  EXPECT_NEAR(region_confidences(frame.confidence, 68)[0], 1.0 / 9, 1e-12);
}

TEST(FitGuidedTrack, RefusesAFitOfAnotherTrack) {
  test::TempDir dir;
  const DriftShot d = make_drift_shot();
  const std::string mine = (dir / "mine.json").string(), other = (dir / "other.json").string();
  write_landmark_track(mine, d.track);
  write_landmark_track(other, d.shot.track);
  const FitStageResult fitted = fit_landmarks_file(
      exact_model(), "additive50", other, default_fit_options(FitMethod::joint));
  write_fit_sidecar((dir / "fit.json").string(), fitted.sidecar);
  try {
    refine_track_with_fit(FrameSequence((dir / "frame.####.exr").string()), mine, fitted.sidecar,
                          (dir / "fit.json").string(), exact_model(), {});
    ADD_FAILURE() << "refined with another track's fit";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, (dir / "fit.json").string());
    EXPECT_EQ(error.context().field, "landmarks.checksum");
    EXPECT_NE(error.message().find("not from " + mine), std::string::npos) << error.message();
  }
  EXPECT_NO_THROW(require_fit_of_track(fitted.sidecar, "fit.json", reference_to(other)));
}

TEST(FitGuidedTrack, RefinementRoundTripsThroughTheTrackFile) {
  test::TempDir dir;
  LandmarkTrack track = make_drift_shot().track;
  track.frames.resize(3);
  track.refinement = TrackRefinement{{"shot.fit.json", 0xdeadbeef}, {"shot.landmarks.json", 0x1234},
                                     1.37, {2, 3}};
  const std::string path = (dir / "refined.json").string();
  write_landmark_track(path, track);
  const LandmarkTrack back = read_landmark_track(path);
  ASSERT_TRUE(back.refinement);
  EXPECT_EQ(back.refinement->fit.path, "shot.fit.json");
  EXPECT_EQ(back.refinement->fit.checksum, 0xdeadbeefu);
  EXPECT_EQ(back.refinement->landmarks.path, "shot.landmarks.json");
  EXPECT_EQ(back.refinement->landmarks.checksum, 0x1234u);
  EXPECT_DOUBLE_EQ(back.refinement->sigma_px, 1.37);
  EXPECT_EQ(back.refinement->repredicted, (std::vector<int>{2, 3}));
  // Written again, the same bytes.
  write_landmark_track((dir / "again.json").string(), back);
  EXPECT_EQ(test::file_bytes(path), test::file_bytes(dir / "again.json"));
  // An unrefined track writes no field.
  track.refinement.reset();
  write_landmark_track(path, track);
  EXPECT_EQ(test::file_bytes(path).find("refined"), std::string::npos);

  nlohmann::json valid = nlohmann::json::parse(test::file_bytes(dir / "again.json"));
  test::expect_each_refused(
      valid,
      {{"negative sigma", [](nlohmann::json& j) { j["refined"]["sigma_px"] = -1; }, {},
        "refined.sigma_px", "positive"},
       {"no fit", [](nlohmann::json& j) { j["refined"].erase("fit"); }, {}, "refined.fit",
        "missing"},
       {"bad checksum", [](nlohmann::json& j) { j["refined"]["fit"]["checksum"] = "xyz"; }, {},
        "refined.fit.checksum", ""}},
      [](const std::string& p) { read_landmark_track(p); });
}

}  // namespace
}  // namespace mien
