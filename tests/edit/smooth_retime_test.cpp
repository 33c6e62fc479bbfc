// The smooth retime (docs/retime.md): source frames only where the expression flow from
// frame t cannot reach the target (flow_reach.hpp), and a source position that moves
// monotonically with bounded speed and acceleration (source_path.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/flow_reach.hpp"
#include "mien/edit/retime.hpp"
#include "mien/edit/source_path.hpp"
#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

// A talking shot of `frames` frames: the jaw a little open, moving a little, with a smile
// rising and falling; `wide_open` frames open the jaw three times wider.
FitSidecar talking_fit(int frames, const std::vector<int>& wide_open = {}) {
  FitSidecar fit;
  fit.model.checksum = model().checksum();
  fit.model.expression_modes = model().expression_modes();
  fit.model.identity_modes = model().identity_modes();
  fit.first_frame = 1001;
  fit.last_frame = 1000 + frames;
  fit.frame_rate = 25.0;
  fit.gamma = model().training_identity(2);
  for (int t = 0; t < frames; ++t) {
    FitFrame frame;
    frame.frame = fit.first_frame + t;
    frame.pose.scale = 4;  // px per cm: a face about 60 px wide
    const double smile = 0.5 * std::pow(std::sin(M_PI * t / (frames - 1.0)), 2);
    double jaw = 0.15 + 0.02 * std::sin(0.7 * t);
    if (std::find(wide_open.begin(), wide_open.end(), frame.frame) != wide_open.end()) jaw = 0.45;
    frame.beta = model().mix_expressions(
        {{"mouthSmile_L", smile}, {"mouthSmile_R", smile}, {"jawOpen", jaw}});
    fit.frames.push_back(frame);
  }
  return fit;
}

EditSpec magnitude(double alpha, const std::string& components, const std::string& frames = "") {
  std::string edit =
      R"({"type": "magnitude", "alpha": )" + std::to_string(alpha) + R"(, "neutral": "model")";
  if (!components.empty()) edit += R"(, "components": [")" + components + R"("])";
  if (!frames.empty()) edit += R"(, "frames": ")" + frames + R"(")";
  return parse_edit_spec(
      R"({"schema": "mien.edit", "version": 1, "ease_frames": 4, "edits": [)" + edit + "}]}",
      "edit.json");
}

// Every limit the smooth map promises: positions inside the shot on the quarter grid, monotone,
// speed within [min, max], acceleration within the limit (the defaults at 25 fps).
void expect_within_limits(const RetimeSidecar& retime) {
  const RetimeSpeedLimits limits;
  const double accel = limits.max_acceleration / 25.0;
  ASSERT_GE(retime.frames.size(), 3u);
  for (size_t t = 0; t < retime.frames.size(); ++t) {
    const double s = retime.frames[t].source_position;
    EXPECT_GE(s, retime.source_first);
    EXPECT_LE(s, retime.source_last);
    EXPECT_EQ(s * kSubdivisions, std::round(s * kSubdivisions))
        << "frame " << retime.frames[t].frame;
    if (t == 0) continue;
    const double speed = s - retime.frames[t - 1].source_position;
    EXPECT_GE(speed, limits.min_speed - 1e-12) << "frame " << retime.frames[t].frame;
    EXPECT_LE(speed, limits.max_speed + 1e-12) << "frame " << retime.frames[t].frame;
    // The speed into frame 1 is free (nothing came before the shot).
    if (t < 2) continue;
    const double before =
        retime.frames[t - 1].source_position - retime.frames[t - 2].source_position;
    EXPECT_LE(std::abs(speed - before), accel + 1e-12) << "frame " << retime.frames[t].frame;
  }
}

TEST(SmoothRetimeTest, WhereTheFlowReachesEveryFrameIsItsOwnSource) {
  // Halving the smile moves the mouth corners by well under the 1 cm the flow reaches and
  // opens nothing: no frame needs another source.
  const FitSidecar fit = talking_fit(120);
  const EditSpec half = magnitude(0.5, "mouthSmile_L\", \"mouthSmile_R");
  const std::vector<FrameReach> reach = flow_reach(model(), fit, apply_edits(half, fit, model()));
  double largest = 0;
  for (const FrameReach& r : reach) {
    EXPECT_TRUE(r.reachable) << r.reason();
    largest = std::max(largest, r.residual_cm);
  }
  EXPECT_GT(largest, 0.05) << "the edit moves the face";
  const RetimeSidecar retime = retime_shot(fit, model(), half);
  for (const RetimeFrame& frame : retime.frames) {
    EXPECT_EQ(frame.source_position, frame.frame);
    EXPECT_EQ(frame.flow_reaches, std::optional(true));
  }
  EXPECT_EQ(retime.edit.at("retime").at("method"), "smooth");
}

TEST(SmoothRetimeTest, AMouthOpenedWiderThanTheFrameTakesAnotherSourceWhereAndOnlyWhereItMust) {
  // Frames 1080-1092 open the jaw wide. Opening the jaw 3x over 1061-1075 asks for a mouth
  // wider than those frames show: the flow cannot invent the interior, so the map must draw
  // from the wide-open frames there, and nowhere it need not.
  std::vector<int> wide;
  for (int f = 1080; f <= 1092; ++f) wide.push_back(f);
  const FitSidecar fit = talking_fit(200, wide);
  const EditSpec open = magnitude(3.0, "jawOpen", "1061-1075");
  const EditedShot edited = apply_edits(open, fit, model());
  const std::vector<FrameReach> reach = flow_reach(model(), fit, edited);
  int first_unreachable = 1 << 30, last_unreachable = -1;
  for (size_t t = 0; t < reach.size(); ++t)
    if (!reach[t].reachable) {
      first_unreachable = std::min(first_unreachable, fit.frames[t].frame);
      last_unreachable = std::max(last_unreachable, fit.frames[t].frame);
      EXPECT_GT(reach[t].mouth_opening_cm, FlowReachOptions().opening_tolerance_cm)
          << fit.frames[t].frame;
    }
  ASSERT_GE(last_unreachable, first_unreachable) << "the wide jaw is beyond frame t's";
  EXPECT_GE(first_unreachable, 1057) << "only the edited section (eased in over 4 frames)";
  EXPECT_LE(last_unreachable, 1079);

  const RetimeSidecar retime = retime_shot(fit, model(), open);
  expect_within_limits(retime);
  // The unreachable frames show a wider mouth than their own (the wide-open frames, or
  // between them; the first, eased in, a little wider); frames the motion need not touch keep s =
  // t. Leaving and returning to the diagonal by up to the band (50 frames) at speeds 0.25-3 and
  // 0.25 per frame of acceleration takes at most the band's reach either side.
  const std::vector<int>& marks = model().landmarks_ibug68();
  const Eigen::VectorXd mean = model().mean_rows(marks);
  const Eigen::MatrixXd basis = model().expression_basis(fit.gamma, marks);
  const auto mouth = [&](const Eigen::VectorXd& beta) {
    const Eigen::VectorXd rows = mean + basis * beta;
    return face_openings(Eigen::Map<const Eigen::Matrix3Xd>(rows.data(), 3, rows.size() / 3))
        .mouth_cm;
  };
  int moved = 0, unreachable = 0;
  double wider_sum = 0;
  for (const RetimeFrame& frame : retime.frames) {
    const size_t t = static_cast<size_t>(frame.frame - fit.first_frame);
    const bool near = frame.frame >= first_unreachable - 50 && frame.frame <= last_unreachable + 50;
    if (!near) {
      EXPECT_EQ(frame.source_position, frame.frame) << "frame " << frame.frame << " need not move";
    }
    moved += frame.source_position != frame.frame;
    EXPECT_EQ(frame.flow_reaches, std::optional(reach[t].reachable));
    if (reach[t].reachable) continue;
    const int k = frame.source_before();
    const double w = frame.source_fraction();
    const Eigen::VectorXd shown =
        w == 0 ? fit.frames[k - fit.first_frame].beta
               : Eigen::VectorXd((1 - w) * fit.frames[k - fit.first_frame].beta +
                                 w * fit.frames[k + 1 - fit.first_frame].beta);
    const double wider = mouth(shown) - mouth(fit.frames[t].beta);
    EXPECT_GT(wider, 0) << "frame " << frame.frame << " shows s = " << frame.source_position;
    wider_sum += wider, ++unreachable;
  }
  EXPECT_GT(wider_sum / unreachable, 0.15) << "the shown mouths are wider by 1.5 mm on average";
  EXPECT_GT(moved, last_unreachable - first_unreachable);
  std::printf("unreachable frames %d-%d; %d frames move\n", first_unreachable, last_unreachable,
              moved);
}

TEST(SmoothRetimeTest, SourcePathKeepsItsLimitsAndFindsTheOptimumOnASmallProblem) {
  // One dimension: the target asks for the value 10 at frames 20-24, which only source
  // frames 40-44 have; every other frame is reachable. The path must get there and back
  // within the limits, and cost no more than any admissible hand-made path.
  const int frames = 60;
  std::vector<Eigen::VectorXd> source(frames, Eigen::VectorXd::Zero(1)), target = source;
  std::vector<bool> reachable(frames, true);
  for (int j = 40; j <= 44; ++j) source[j](0) = 10;
  for (int t = 20; t <= 24; ++t) target[t](0) = 10, reachable[t] = false;
  SourcePathOptions options;
  options.band = 30;
  // The flow reaches from frame t itself only.
  const FlowReaches own = [&](int t, int k, double w) { return reachable[t] && k == t && w == 0; };
  const SourcePath path = smooth_source_path(target, source, own, options);
  ASSERT_EQ(path.position.size(), static_cast<size_t>(frames));
  EXPECT_EQ(path.position.front(), 0);
  EXPECT_EQ(path.position.back(), frames - 1);
  for (int t = 1; t < frames; ++t) {
    const double speed = path.position[t] - path.position[t - 1];
    EXPECT_GE(speed, options.min_speed);
    EXPECT_LE(speed, options.max_speed);
    if (t >= 2) {
      EXPECT_LE(std::abs(speed - (path.position[t - 1] - path.position[t - 2])),
                options.max_acceleration + 1e-12);
    }
  }
  for (int t = 20; t <= 24; ++t) {
    EXPECT_GE(path.position[t], 40) << t;
    EXPECT_LE(path.position[t], 44) << t;
  }
  // Frames the motion cannot need stay put: the ramp there and back covers ~20 frames each way.
  EXPECT_EQ(path.position[0], 0);
  EXPECT_EQ(path.position[59], 59);
  // The identity path is admissible and pays the distance 10 at five frames.
  EXPECT_LT(path.cost, 50);
  // Band 0: only the identity, which is what the reachable frames want and the rest pay for.
  options.band = 0;
  const SourcePath identity = smooth_source_path(target, source, own, options);
  for (int t = 0; t < frames; ++t) EXPECT_EQ(identity.position[t], t);
  EXPECT_NEAR(identity.cost, 50, 1e-9);
}

TEST(SmoothRetimeTest, ExcludedFramesAreSteppedOverOrRefused) {
  const int frames = 40;
  std::vector<Eigen::VectorXd> source(frames, Eigen::VectorXd::Zero(1)), target = source;
  const FlowReaches nowhere = [](int, int, double) { return false; };
  SourcePathOptions options;
  options.band = 10;
  options.excluded.assign(frames, false);
  options.excluded[20] = true;  // one lost frame: crossed at speed 2 or more
  const SourcePath path = smooth_source_path(target, source, nowhere, options);
  for (int t = 0; t < frames; ++t) {
    EXPECT_FALSE(path.position[t] > 19 && path.position[t] < 21)
        << "frame " << t << " shows lost frame 20";
  }
  for (int f = 18; f <= 24; ++f) options.excluded[f] = true;  // seven: beyond the fastest step
  EXPECT_THROW(smooth_source_path(target, source, nowhere, options), Error);
}

TEST(SmoothRetimeTest, OptionsAreRefusedNamingTheField) {
  const auto field_of = [](const auto& make_bad) {
    RetimeOptions options;
    make_bad(options);
    try {
      options.validate();
    } catch (const Error& error) {
      return error.context().field;
    }
    return std::string("accepted");
  };
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.speed.min_speed = 1.5; }), "min_speed");
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.speed.max_speed = 0.5; }), "max_speed");
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.speed.max_acceleration = 0; }), "max_acceleration");
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.reach.max_residual_cm = NAN; }), "max_residual_cm");
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.reach.opening_tolerance_cm = -1; }),
            "opening_tolerance_cm");
  EXPECT_EQ(field_of([](RetimeOptions& o) { o.reach.eye_opening_tolerance_cm = 101; }),
            "eye_opening_tolerance_cm");
  // A search too large for memory is refused before anything is allocated, naming the band.
  const std::vector<Eigen::VectorXd> long_shot(200000, Eigen::VectorXd::Zero(1));
  SourcePathOptions wide;
  wide.band = 100000;
  try {
    smooth_source_path(
        long_shot, long_shot, [](int, int, double) { return false; }, wide);
    ADD_FAILURE() << "a search of terabytes was started";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "band");
  }
  EXPECT_EQ(parse_retime_method("paper"), RetimeMethod::paper);
  EXPECT_THROW(parse_retime_method("fast"), Error);
}

}  // namespace
}  // namespace mien
