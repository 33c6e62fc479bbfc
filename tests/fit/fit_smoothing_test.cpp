// `--smoothing auto` (core/include/mien/fit/smoothing.hpp) on synthetic shots with known
// truth: a shot whose expressions are fast gets less smoothing than a slow one, the choice
// predicts held-out points no worse than the defaults (measured here with converged fits,
// independently of the search's own short ones), the slow shot keeps its truth's jitter, and
// the stage records the choice in the sidecar.
#include "mien/fit/smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "held_out.hpp"
#include "mien/base/error.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/stage/fit_stage.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

const FaceModel& exact_model() {
  static const FaceModel model = read_face_model(test::model_path("additive50").string());
  return model;
}

test::SyntheticShot shot(double smile_cycles) {
  test::SyntheticShotOptions options;  // T = 120, σ = 1 px
  options.smile_cycles = smile_cycles;
  return test::make_synthetic_shot(exact_model(), options);
}

// The held-out mouth RMS of λ1, λ2 on `shot`, fitted to convergence (tests/support/held_out.hpp:
// the same hold-out as the search, measured apart from it so that the test does not grade
// the search by its own short fits).
double converged_held_out_px(const test::SyntheticShot& shot, double lambda_velocity,
                             double lambda_acceleration) {
  FitOptions options = default_fit_options(FitMethod::joint);
  options.lambda_velocity = lambda_velocity;
  options.lambda_acceleration = lambda_acceleration;
  options.max_iterations = 100;
  const test::HeldOut held = test::held_out_mouth_error(exact_model(), shot.track, options);
  EXPECT_NE(held.fit.termination, FitTermination::iteration_cap);
  EXPECT_EQ(held.points, 24 * 20);
  return held.rms_px;
}

struct Searched {
  test::SyntheticShot shot;
  SmoothingChoice choice;
};

const Searched& searched(double smile_cycles) {
  static std::map<double, Searched> cache;
  auto it = cache.find(smile_cycles);
  if (it == cache.end()) {
    Searched s{shot(smile_cycles), {}};
    s.choice = choose_smoothing(exact_model(), s.shot.track, default_fit_options(FitMethod::joint));
    std::printf("smile cycles %g:\n%s", smile_cycles, smoothing_report(s.choice).c_str());
    it = cache.emplace(smile_cycles, std::move(s)).first;
  }
  return it->second;
}

TEST(FitSmoothingTest, FastExpressionsGetLessSmoothingThanSlowOnes) {
  const SmoothingChoice& slow = searched(1).choice;
  const SmoothingChoice& fast = searched(15).choice;
  ASSERT_FALSE(slow.cancelled);
  ASSERT_FALSE(fast.cancelled);
  EXPECT_LT(fast.lambda_velocity, slow.lambda_velocity);
  EXPECT_LT(fast.lambda_acceleration, slow.lambda_acceleration);
  // The fast shot's truth changes every 8 frames: the defaults smooth it away.
  EXPECT_LE(fast.lambda_acceleration, 0.25 * default_fit_options(FitMethod::joint).lambda_acceleration);
  // A whole short shot is searched, 6 coarse steps and 2 refined.
  EXPECT_TRUE(fast.whole_shot);
  EXPECT_EQ(fast.sample_frames, 120);
  EXPECT_EQ(fast.candidates.size(), 8u);
}

TEST(FitSmoothingTest, ChoicePredictsHeldOutPointsNoWorseThanTheDefaults) {
  const FitOptions defaults = default_fit_options(FitMethod::joint);
  for (double cycles : {1.0, 15.0}) {
    const Searched& s = searched(cycles);
    const double at_defaults =
        converged_held_out_px(s.shot, defaults.lambda_velocity, defaults.lambda_acceleration);
    const double chosen =
        converged_held_out_px(s.shot, s.choice.lambda_velocity, s.choice.lambda_acceleration);
    std::printf("smile cycles %g: held-out mouth %.4f px at the defaults, %.4f px chosen\n", cycles,
                at_defaults, chosen);
    // The slow shot may tie (the defaults were chosen on it), within the search's margin.
    EXPECT_LE(chosen, at_defaults * 1.01) << cycles << " smile cycles";
  }
  // On the fast one the defaults are clearly worse.
  const Searched& fast = searched(15);
  EXPECT_LT(converged_held_out_px(fast.shot, fast.choice.lambda_velocity, fast.choice.lambda_acceleration),
            0.9 * converged_held_out_px(fast.shot, defaults.lambda_velocity, defaults.lambda_acceleration));
}

// Issue 15's condition: with auto, the synthetic shot's fitted jitter stays 0.5-2× its truth's.
// Through the stage, as `mien fit --smoothing auto` runs it; the choice is in the sidecar and
// survives writing and reading it.
TEST(FitSmoothingTest, AutoKeepsTheSyntheticShotsJitterAndRecordsTheChoice) {
  const test::SyntheticShot slow = shot(1);
  const test::TempDir dir;
  const std::string track = (dir / "shot.landmarks.json").string();
  write_landmark_track(track, slow.track);
  int calls = 0;
  const FitStageResult fit = fit_landmarks_file(
      exact_model(), "additive50", track, default_fit_options(FitMethod::joint),
      [&](const ProgressStep&) { return ++calls > 0; }, SmoothingMode::automatic);
  ASSERT_TRUE(fit.smoothing);
  EXPECT_GT(calls, 8);  // the search's iterations and the fit's
  std::vector<Eigen::VectorXd> beta;
  for (const FitFrame& frame : fit.result.frames) beta.push_back(frame.beta);
  const double jitter = test::jitter(beta), truth = test::jitter(slow.beta);
  std::printf("auto: jitter %.4f, truth's %.4f (%.2fx)\n", jitter, truth, jitter / truth);
  EXPECT_GE(jitter, 0.5 * truth) << "frozen";
  EXPECT_LE(jitter, 2.0 * truth) << "noisy";

  const std::string path = (dir / "shot.fit.json").string();
  write_fit_sidecar(path, fit.sidecar);
  const FitSidecar read = read_fit_sidecar(path);
  EXPECT_EQ(read.options.at("lambda_velocity").get<double>(), fit.smoothing->lambda_velocity);
  EXPECT_EQ(read.options.at("lambda_acceleration").get<double>(), fit.smoothing->lambda_acceleration);
  const nlohmann::json& record = read.options.at("smoothing");
  EXPECT_EQ(record.at("mode"), "auto");
  ASSERT_EQ(record.at("candidates").size(), fit.smoothing->candidates.size());
  const nlohmann::json& chosen = record.at("candidates").at(record.at("chosen").get<size_t>());
  EXPECT_EQ(chosen.at("lambda_velocity").get<double>(), fit.smoothing->lambda_velocity);
  EXPECT_EQ(chosen.at("held_out_rms_px").get<double>(),
            fit.smoothing->candidates[static_cast<size_t>(fit.smoothing->chosen)].held_out_rms_px);
  // The default mode writes no record (absent = default, as in sidecars from before).
  const FitStageResult plain = fit_landmarks_file(exact_model(), "additive50", track,
                                                  default_fit_options(FitMethod::joint));
  EXPECT_FALSE(plain.smoothing);
  EXPECT_FALSE(plain.sidecar.options.contains("smoothing"));
}

// A shot longer than 3 windows of 150 frames is searched on those windows only, and still
// finds the fast truth's smaller λ's.
TEST(FitSmoothingTest, LongShotIsSearchedOnWindows) {
  test::SyntheticShotOptions options;
  options.frames = 600;
  options.smile_cycles = 75;  // as fast as 15 in 120 frames
  const test::SyntheticShot long_shot = test::make_synthetic_shot(exact_model(), options);
  const SmoothingChoice choice =
      choose_smoothing(exact_model(), long_shot.track, default_fit_options(FitMethod::joint));
  std::printf("600 frames, fast:\n%s", smoothing_report(choice).c_str());
  EXPECT_FALSE(choice.whole_shot);
  EXPECT_EQ(choice.sample_frames, 450);
  EXPECT_EQ(choice.held_out_points, 3 * 30 * 20);  // every 5th frame of each window, 20 mouth points
  EXPECT_TRUE(choice.whole_shot_fit.frames.empty());
  EXPECT_LE(choice.lambda_acceleration, 0.25 * default_fit_options(FitMethod::joint).lambda_acceleration);
}

TEST(FitSmoothingTest, CancelDuringTheSearchFitsNothing) {
  const test::TempDir dir;
  const std::string track = (dir / "shot.landmarks.json").string();
  write_landmark_track(track, shot(1).track);
  const FitStageResult fit = fit_landmarks_file(
      exact_model(), "additive50", track, default_fit_options(FitMethod::joint),
      [](const ProgressStep& step) { return step.done < 3; }, SmoothingMode::automatic);
  ASSERT_TRUE(fit.smoothing);
  EXPECT_TRUE(fit.smoothing->cancelled);
  EXPECT_EQ(fit.result.termination, FitTermination::cancelled);
  EXPECT_TRUE(fit.result.frames.empty());
}

TEST(FitSmoothingTest, BadValuesAreRefusedNamingTheOption) {
  EXPECT_EQ(parse_smoothing_mode("auto", "--smoothing"), SmoothingMode::automatic);
  EXPECT_EQ(parse_smoothing_mode("default", "--smoothing"), SmoothingMode::given);
  try {
    parse_smoothing_mode("fast", "--smoothing");
    FAIL() << "accepted 'fast'";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "--smoothing");
    EXPECT_NE(std::string(error.what()).find("default, auto"), std::string::npos) << error.what();
  }
  FitOptions per_frame = default_fit_options(FitMethod::per_frame);
  EXPECT_THROW(choose_smoothing(exact_model(), shot(1).track, per_frame), Error);
  SmoothingSearchOptions search;
  search.hold_out_every = 1;  // every frame held out: nothing left to fit the mouth with
  EXPECT_THROW(search.validate(), Error);
  // A warm start from another frame range is refused, not misread.
  const FitResult& start = searched(1).choice.whole_shot_fit;
  ASSERT_EQ(start.frames.size(), 120u);
  test::SyntheticShotOptions short_shot;
  short_shot.frames = 40;
  EXPECT_THROW(fit_shot_from(exact_model(), test::make_synthetic_shot(exact_model(), short_shot).track,
                             default_fit_options(FitMethod::joint), start),
               Error);
}

}  // namespace
}  // namespace mien
