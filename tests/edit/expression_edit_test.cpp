// The edits of §5 on a fitted shot: Eq. 25 with and without named components, replacement
// by interpolation and through a key frame, identity change, easing, and edit files.
#include "mien/edit/expression_edit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mien/base/error.hpp"
#include "mien/edit/retime.hpp"
#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

// A fit of 60 frames: a smile rising and falling, made from the model's named expressions.
FitSidecar smile_fit() {
  FitSidecar fit;
  fit.model.checksum = model().checksum();
  fit.model.expression_modes = model().expression_modes();
  fit.model.identity_modes = model().identity_modes();
  fit.first_frame = 1001;
  fit.last_frame = 1060;
  fit.gamma = model().training_identity(2);
  for (int f = fit.first_frame; f <= fit.last_frame; ++f) {
    const double smile = std::pow(std::sin(M_PI * (f - fit.first_frame) / 59.0), 2);
    FitFrame frame;
    frame.frame = f;
    frame.beta = model().mix_expressions(
        {{"mouthSmile_L", smile}, {"mouthSmile_R", smile}, {"eyeBlink_L", 0.3 * smile}});
    fit.frames.push_back(frame);
  }
  return fit;
}

EditSpec spec(const std::string& edits, int ease = 4) {
  return parse_edit_spec(R"({"schema": "mien.edit", "version": 1, "ease_frames": )" +
                             std::to_string(ease) + R"(, "edits": )" + edits + "}",
                         "edit.json");
}

TEST(ExpressionEditTest, AlphaOneChangesNothingExactly) {
  const FitSidecar fit = smile_fit();
  const EditedShot edited =
      apply_edits(spec(R"([{"type": "magnitude", "alpha": 1.0}])"), fit, model());
  for (size_t t = 0; t < fit.frames.size(); ++t)
    ASSERT_EQ(edited.target_beta[t], fit.frames[t].beta) << t;
  EXPECT_EQ(edited.target_gamma, fit.gamma);
  const RetimeSidecar retime =
      retime_shot(fit, model(), spec(R"([{"type": "magnitude", "alpha": 1.0}])"));
  for (const RetimeFrame& frame : retime.frames) ASSERT_EQ(frame.source_position, frame.frame);
}

TEST(ExpressionEditTest, MagnitudeFollowsEquation25) {
  const FitSidecar fit = smile_fit();
  const EditedShot edited = apply_edits(
      spec(R"([{"type": "magnitude", "alpha": 0.5, "neutral_frame": 1001}])"), fit, model());
  const Eigen::VectorXd& neutral = fit.frames[0].beta;
  for (size_t t = 0; t < fit.frames.size(); ++t)
    EXPECT_LT((edited.target_beta[t] - (neutral + 0.5 * (fit.frames[t].beta - neutral))).norm(),
              1e-12)
        << t;
}

TEST(ExpressionEditTest, NamedComponentsScaleOnlyThemselves) {
  // On the additive model the named expressions are its coordinates, so removing the smile
  // must leave exactly the blink. (On the bilinear model 53 names span 40 modes and the
  // split is the minimum-norm one: approximate.)
  const FaceModel additive = read_face_model(test::model_path("additive50").string());
  FitSidecar fit;
  fit.model.checksum = additive.checksum();
  fit.model.expression_modes = additive.expression_modes();
  fit.model.identity_modes = additive.identity_modes();
  fit.first_frame = fit.last_frame = 1;
  fit.gamma = additive.mean_identity();
  FitFrame frame;
  frame.frame = 1;
  frame.beta =
      additive.mix_expressions({{"mouthSmile_L", 0.8}, {"mouthSmile_R", 0.7}, {"eyeBlink_L", 0.3}});
  fit.frames.push_back(frame);
  const EditedShot edited = apply_edits(
      spec(
          R"([{"type": "magnitude", "alpha": 0.0, "neutral": "model", "components": ["mouthSmile_L", "mouthSmile_R"]}])"),
      fit, additive);
  EXPECT_LT((edited.target_beta[0] - additive.mix_expressions({{"eyeBlink_L", 0.3}})).norm(), 1e-9);
  const EditedShot doubled = apply_edits(
      spec(
          R"([{"type": "magnitude", "alpha": 2.0, "neutral": "model", "components": ["eyeBlink_L"]}])"),
      fit, additive);
  EXPECT_LT((doubled.target_beta[0] -
             additive.mix_expressions(
                 {{"mouthSmile_L", 0.8}, {"mouthSmile_R", 0.7}, {"eyeBlink_L", 0.6}}))
                .norm(),
            1e-9);
}

// A subject whose rest is not the model's: every frame carries `rest` (a mix of named
// expressions), a smile rises to `peak` and falls over 40 frames.
FitSidecar resting_fit(const std::vector<std::pair<std::string, double>>& rest, double peak) {
  FitSidecar fit = smile_fit();
  fit.last_frame = fit.first_frame + 39;
  fit.frames.resize(40);
  for (int t = 0; t < 40; ++t) {
    const double smile =
        t < 10 || t >= 30 ? 0.0 : peak * std::pow(std::sin(M_PI * (t - 10) / 20.0), 2);
    std::vector<std::pair<std::string, double>> mix = rest;
    mix.push_back({"mouthSmile_L", smile});
    mix.push_back({"mouthSmile_R", smile});
    fit.frames[t].beta = model().mix_expressions(mix);
  }
  return fit;
}

TEST(ExpressionEditTest, DefaultNeutralIsTheShotsOwnSoSuppressingNeverRaisesTheSmile) {
  // The subject rests with the corners down (smile −0.4 against the model) and smiles to +0.1:
  // suppressing about the model's neutral pulls the rest up toward 0, a smile where there was
  // none. The shot's neutral (where the smile is weakest) keeps the rest where it is.
  const std::vector<std::string> smile = {"mouthSmile_L", "mouthSmile_R"};
  const FitSidecar fit = resting_fit({{"mouthSmile_L", -0.4}, {"mouthSmile_R", -0.4}}, 0.5);
  const auto strength = [&](const Eigen::VectorXd& beta) {
    return expression_strength(model(), beta, smile);
  };
  const std::string components = R"(, "components": ["mouthSmile_L", "mouthSmile_R"]}])";
  const EditedShot shot =
      apply_edits(spec(R"([{"type": "magnitude", "alpha": 0.5)" + components), fit, model());
  ASSERT_TRUE(shot.neutral_frames[0].has_value());
  const int chosen = *shot.neutral_frames[0];
  EXPECT_TRUE(chosen < fit.first_frame + 10 || chosen >= fit.first_frame + 30)
      << "a resting frame, not " << chosen;
  double raised_by_shot = -1, raised_by_model = -1;
  const EditedShot about_model =
      apply_edits(spec(R"([{"type": "magnitude", "alpha": 0.5, "neutral": "model")" + components),
                  fit, model());
  EXPECT_FALSE(about_model.neutral_frames[0].has_value());
  for (size_t t = 0; t < fit.frames.size(); ++t) {
    const double source = strength(fit.frames[t].beta);
    raised_by_shot = std::max(raised_by_shot, strength(shot.target_beta[t]) - source);
    raised_by_model = std::max(raised_by_model, strength(about_model.target_beta[t]) - source);
  }
  EXPECT_LE(raised_by_shot, 1e-6) << "suppression about the shot's neutral raises no frame";
  EXPECT_GE(raised_by_model, 0.15) << "about the model's neutral the rest rises (the fault)";

  // Without components: the frame nearest the model's neutral, here a resting frame (the rest
  // is a brow that never moves), about which the resting frames stay exactly as they were.
  const FitSidecar brow = resting_fit({{"browDown_L", 0.4}, {"browDown_R", 0.4}}, 1.0);
  const EditedShot whole =
      apply_edits(spec(R"([{"type": "magnitude", "alpha": 0.5}])"), brow, model());
  ASSERT_TRUE(whole.neutral_frames[0].has_value());
  EXPECT_EQ(*whole.neutral_frames[0], shot_neutral_frame(brow, model()));
  for (int t : {0, 5, 35, 39})
    EXPECT_LT((whole.target_beta[t] - brow.frames[t].beta).norm(), 1e-9) << t;
}

TEST(ExpressionEditTest, FramesWithoutLandmarksAreNeverTheNeutralOrTheKeyFrame) {
  FitSidecar fit = smile_fit();
  fit.frames[0].pose_interpolated = true;  // 1001, the frame nearest the model's neutral
  EXPECT_NE(shot_neutral_frame(fit, model()), 1001);
  EXPECT_EQ(shot_neutral_frame(fit, model()), 1060) << "the other resting frame";
  fit.frames[4].pose_interpolated = true;  // 1005
  for (const std::string& edit :
       {std::string(R"([{"type": "magnitude", "alpha": 0.5, "neutral_frame": 1005}])"),
        std::string(R"([{"type": "replace", "frames": "1021-1039", "key_frame": 1005}])")}) {
    try {
      apply_edits(spec(edit), fit, model());
      ADD_FAILURE() << "accepted frame 1005 without landmarks: " << edit;
    } catch (const Error& error) {
      EXPECT_EQ(error.context().frame, 1005);
      EXPECT_THAT(error.message(), HasSubstr("no landmarks"));
    }
  }
  for (FitFrame& frame : fit.frames) frame.pose_interpolated = true;
  EXPECT_THROW(shot_neutral_frame(fit, model()), Error);
}

TEST(ExpressionEditTest, RetimeNeverCopiesAFrameWithoutLandmarks) {
  // Halving the smile with wide DTW limits holds the half-smile frames; mark the ones it used
  // as lost, and the map must find others.
  FitSidecar fit = smile_fit();
  DtwOptions wide;
  wide.band = wide.max_step = wide.max_hold = 30;
  const EditSpec half = spec(R"([{"type": "magnitude", "alpha": 0.5, "neutral_frame": 1001}])");
  const RetimeSidecar before = retime_shot(fit, model(), half, wide);
  std::vector<int> lost;
  for (const RetimeFrame& frame : before.frames)  // the paper's DTW: whole source frames
    if (frame.source_position != frame.frame && frame.source_position != 1001 &&
        frame.source_position != 1060)
      lost.push_back(frame.source_before());
  ASSERT_GE(lost.size(), 5u) << "the wide map copies frames";
  for (int f : lost) fit.frames[f - 1001].pose_interpolated = true;
  const RetimeSidecar after = retime_shot(fit, model(), half, wide);
  for (const RetimeFrame& frame : after.frames)
    EXPECT_FALSE(fit.frames[frame.source_before() - 1001].pose_interpolated)
        << "frame " << frame.frame << " copies lost frame " << frame.source_position;
  fit.frames.back().pose_interpolated = true;
  try {
    retime_shot(fit, model(), half, wide);
    ADD_FAILURE() << "a lost last frame was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 1060);
  }
}

// How a retime realises a components edit: the longest run of one source frame, the largest
// step, and the RMS of the retimed faces' strength minus the target's.
struct RetimeFigures {
  int longest_hold = 1, largest_jump = 0;
  double strength_rms = 0;
};
RetimeFigures retime_figures(const FitSidecar& fit, const RetimeSidecar& retime,
                             const std::vector<std::string>& names) {
  RetimeFigures figures;
  int hold = 1;
  for (size_t t = 0; t < retime.frames.size(); ++t) {
    const RetimeFrame& frame = retime.frames[t];
    const double error =
        expression_strength(model(), fit.frames[frame.source_before() - fit.first_frame].beta, names) -
        expression_strength(model(), frame.target_beta, names);
    figures.strength_rms += error * error / static_cast<double>(retime.frames.size());
    if (t == 0) continue;
    const int step = frame.source_before() - retime.frames[t - 1].source_before();
    hold = step == 0 ? hold + 1 : 1;
    figures.longest_hold = std::max(figures.longest_hold, hold);
    figures.largest_jump = std::max(figures.largest_jump, step);
  }
  figures.strength_rms = std::sqrt(figures.strength_rms);
  return figures;
}

TEST(ExpressionEditTest, PaperRetimeFollowsTheEditedSmileWithShortHoldsAndJumps) {
  // 160 frames of talking (the jaw opens and closes every few frames, more than the smile
  // moves β) with a smile that rises over 20 frames, holds 60 and falls: halving the smile
  // should pick less smiling frames nearby, not the ones where the jaw matches, and never
  // freeze. The old defaults (step 2, hold 2, bias 0.05, plain distance) lag behind and match
  // the jaw: their strength error is close to doing nothing (the identity map).
  FitSidecar fit = smile_fit();
  fit.last_frame = fit.first_frame + 159;
  fit.frames.resize(160);
  for (int t = 0; t < 160; ++t) {
    const double rise = std::clamp((t - 30) / 20.0, 0.0, 1.0),
                 fall = std::clamp((130 - t) / 20.0, 0.0, 1.0);
    const double smile =
        0.9 * std::min(rise, fall) * std::min(rise, fall) * (3 - 2 * std::min(rise, fall));
    const double jaw = 0.6 * std::abs(std::sin(1.3 * t));
    fit.frames[t].frame = fit.first_frame + t;
    fit.frames[t].beta = model().mix_expressions(
        {{"mouthSmile_L", smile}, {"mouthSmile_R", smile}, {"jawOpen", jaw}});
  }
  const std::vector<std::string> smile = {"mouthSmile_L", "mouthSmile_R"};
  const EditSpec half = spec(
      R"([{"type": "magnitude", "alpha": 0.5, "components": ["mouthSmile_L", "mouthSmile_R"]}])");
  // The paper's DTW (the smooth method keeps s = t wherever the flow reaches, so its source
  // strength is not the measure: smooth_retime_test.cpp).
  DtwOptions identity;
  identity.band = 0;
  DtwOptions old;
  old.max_step = 2, old.max_hold = 2, old.bias = 0.05;
  RetimeOptions old_options(old);
  old_options.component_weight = 1;
  RetimeOptions paper;
  paper.method = RetimeMethod::paper;
  const RetimeFigures now = retime_figures(fit, retime_shot(fit, model(), half, paper), smile),
                      before =
                          retime_figures(fit, retime_shot(fit, model(), half, old_options), smile),
                      none = retime_figures(fit, retime_shot(fit, model(), half, identity), smile);
  EXPECT_LE(now.longest_hold, 12) << "0.48 s at 25 fps";
  EXPECT_LE(now.largest_jump, 6);
  EXPECT_LT(now.strength_rms, 0.6 * none.strength_rms);
  EXPECT_GT(before.strength_rms, 0.6 * none.strength_rms) << "the fault the defaults fix";
}

TEST(ExpressionEditTest, ExpressionNamesTakePlusOrComma) {
  const std::vector<std::string> both = {"mouthSmile_L", "mouthSmile_R"};
  EXPECT_EQ(parse_expression_names("mouthSmile_L+mouthSmile_R", "--strength"), both);
  EXPECT_EQ(parse_expression_names("mouthSmile_L,mouthSmile_R", "--components"), both);
  EXPECT_EQ(parse_expression_names("jawOpen", "--strength"), std::vector<std::string>{"jawOpen"});
  for (const char* bad : {"", "a++b", "a+", ",b"})
    EXPECT_THROW(parse_expression_names(bad, "--components"), Error) << bad;
}

TEST(ExpressionEditTest, StrengthIsZeroAtTheNeutralAndOneAtTheFullMix) {
  // What `mien expressions` and the retime plot report: the projection of β − neutral on
  // the direction of the named mix.
  const std::vector<std::string> smile = {"mouthSmile_L", "mouthSmile_R"};
  EXPECT_NEAR(expression_strength(model(), model().neutral_expression(), smile), 0.0, 1e-12);
  for (double w : {0.25, 1.0, 1.5})
    EXPECT_NEAR(expression_strength(model(),
                                    model().mix_expressions({{smile[0], w}, {smile[1], w}}), smile),
                w, 1e-9);
  // Another expression adds nothing on the additive model, where the names are the modes.
  static const FaceModel additive = read_face_model(test::model_path("additive").string());
  EXPECT_NEAR(expression_strength(additive, additive.mix_expressions({{"jawOpen", 1.0}}), smile),
              0.0, 1e-12);
  EXPECT_NEAR(expression_strength(additive, additive.mix_expressions({{smile[0], 0.5}}), smile),
              0.25, 1e-12);  // one side at half: a quarter of the two-sided direction
  EXPECT_THROW(expression_strength(model(), model().neutral_expression(), {"noSuchExpression"}),
               Error);
}

TEST(ExpressionEditTest, StrengthPeakIsTheSectionAboveHalfWayFromTheMedian) {
  // A resting level of −0.4 with one bump to 0.2 at index 7: half-way is −0.1.
  const std::vector<double> values = {-0.4, -0.4, -0.4, -0.4, -0.3, -0.05, 0.1,
                                      0.2,  0.0,  -0.2, -0.4, -0.4, -0.4};
  const StrengthPeak p = find_strength_peak(values);
  EXPECT_DOUBLE_EQ(p.median, -0.4);
  EXPECT_DOUBLE_EQ(p.peak, 0.2);
  EXPECT_EQ(p.peak_index, 7u);
  EXPECT_EQ(p.first, 5u);  // −0.05 > −0.1, −0.3 is not
  EXPECT_EQ(p.last, 8u);   // 0.0 > −0.1, −0.2 is not
  EXPECT_TRUE(p.clear);    // 0.6 above the median
  EXPECT_THROW(find_strength_peak({}), Error);
  // Issue 15: an expression that never occurs (a flat −0.3 with noise of ±0.03) still has a
  // largest value; it is not a clear peak, whatever its sign.
  std::vector<double> flat;
  for (int i = 0; i < 200; ++i) flat.push_back(-0.3 + 0.03 * std::sin(1.7 * i));
  EXPECT_FALSE(find_strength_peak(flat).clear);
  std::vector<double> raised = flat;
  raised[120] = -0.3 + kClearPeakRise + 0.01;  // just enough, though still negative
  EXPECT_TRUE(find_strength_peak(raised).clear);
}

TEST(ExpressionEditTest, EaseInAndOutIsContinuousInsideTheShot) {
  const FitSidecar fit = smile_fit();
  const EditedShot edited = apply_edits(
      spec(R"([{"type": "magnitude", "alpha": 2.0, "frames": "1020-1040"}])", 5), fit, model());
  EXPECT_EQ(edited.target_beta[1019 - 1001], fit.frames[1019 - 1001].beta);  // outside: untouched
  EXPECT_EQ(edited.target_beta[1041 - 1001], fit.frames[1041 - 1001].beta);
  // An eased edit never pops: from frame to frame it changes by at most the original motion
  // plus the edit's full size times the ramp's steepest slope (smoothstep: 1.5 / (ease + 1)).
  double largest_jump = 0, largest_original = 0, largest_edit = 0;
  for (size_t t = 1; t < fit.frames.size(); ++t) {
    largest_jump =
        std::max(largest_jump, (edited.target_beta[t] - edited.target_beta[t - 1]).norm());
    largest_original =
        std::max(largest_original, (fit.frames[t].beta - fit.frames[t - 1].beta).norm());
    largest_edit = std::max(
        largest_edit, (fit.frames[t].beta - model().neutral_expression()).norm());  // (α − 1) = 1
  }
  EXPECT_LE(largest_jump, largest_original + 1.5 / 6.0 * largest_edit + 1e-9);
  for (int f = 1015; f <= 1045; ++f) {
    const double w = ease_weight(f, 1020, 1040, 5, 1001, 1060);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.0);
    if (f > 1015) {
      EXPECT_LE(std::abs(w - ease_weight(f - 1, 1020, 1040, 5, 1001, 1060)), 0.35) << f;
    }
  }
  EXPECT_EQ(ease_weight(1030, 1020, 1040, 5, 1001, 1060), 1.0);
  EXPECT_EQ(ease_weight(1001, 1001, 1060, 5, 1001, 1060), 1.0) << "no ease at the shot's own ends";
}

TEST(ExpressionEditTest, ReplacementReachesTheBoundariesAndTheKeyFrame) {
  const FitSidecar fit = smile_fit();
  const auto beta = [&](int frame) { return fit.frames[frame - 1001].beta; };
  const EditedShot plain =
      apply_edits(spec(R"([{"type": "replace", "frames": "1021-1039"}])"), fit, model());
  // Linear from frame 1020 to frame 1040: at the ends one step in, at the middle halfway.
  EXPECT_LT((plain.target_beta[1030 - 1001] - 0.5 * (beta(1020) + beta(1040))).norm(), 1e-12);
  EXPECT_EQ(plain.target_beta[1020 - 1001], beta(1020));
  EXPECT_EQ(plain.target_beta[1040 - 1001], beta(1040));
  const EditedShot keyed = apply_edits(
      spec(R"([{"type": "replace", "frames": "1021-1039", "key_frame": 1005}])"), fit, model());
  EXPECT_LT((keyed.target_beta[1030 - 1001] - beta(1005)).norm(), 1e-12)
      << "the key frame's β sits at the centre";
}

TEST(ExpressionEditTest, IdentityMovesTowardTheTrainingIdentity) {
  const FitSidecar fit = smile_fit();
  const EditedShot edited = apply_edits(
      spec(R"([{"type": "identity", "alpha": 0.5, "training_identity": 7}])"), fit, model());
  EXPECT_LT(
      (edited.target_gamma - (fit.gamma + 0.5 * (model().training_identity(7) - fit.gamma))).norm(),
      1e-12);
}

TEST(ExpressionEditTest, MalformedEditFilesAreRefusedNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"([{"type": "squint", "alpha": 1}])", "edits[0].type"},
      {R"([{"type": "magnitude"}])", "edits[0].alpha"},
      {R"([{"type": "replace"}])", "edits[0].frames"},
      {R"([{"type": "magnitude", "alpha": 1, "frames": "5-2"}])", "edits[0].frames"},
      {R"([{"type": "identity", "alpha": 1}])", "edits[0]"},
      {R"([])", "edits"},
  };
  for (const auto& [edits, field] : cases) {
    try {
      spec(edits);
      ADD_FAILURE() << "accepted " << edits;
    } catch (const Error& error) {
      EXPECT_EQ(error.context().field, field) << edits;
      EXPECT_EQ(error.context().file, "edit.json");
    }
  }
  // ease_frames 2e9 was accepted and made the edit silently ease over the whole shot.
  try {
    spec(R"([{"type": "magnitude", "alpha": 1}])", 2'000'000'000);
    ADD_FAILURE() << "ease_frames 2e9 accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "ease_frames");
  }
  EXPECT_THROW(apply_edits(spec(R"([{"type": "magnitude", "alpha": 1, "frames": "900-1010"}])"),
                           smile_fit(), model()),
               Error);
  EXPECT_THROW(apply_edits(spec(R"([{"type": "magnitude", "alpha": 1, "components": ["smirk"]}])"),
                           smile_fit(), model()),
               Error);
}

}  // namespace
}  // namespace mien
