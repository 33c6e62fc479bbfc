// Non-square pixels (issue 15): a real non-square-pixel shot made from franck (each frame
// stretched to 480 columns of pixels 0.75 as wide as tall, PixelAspectRatio 0.75 in the
// header, as NTSC DV's 0.9 but stronger) tracked and fitted as the
// square shot is, the pose that projects to the frame's pixels, and the pixel_aspect fields
// of the landmark track and the fit sidecar (round trips and refusals).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "mien/base/error.hpp"
#include "mien/fit/fit.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/model_file.hpp"
#include "mien/model/pose.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/stage/track_stage.hpp"
#include "mien/track/landmark_tracker.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;

constexpr double kAspect = 0.75;  // 360 px wide franck becomes 480 px of 0.75 width

// franck frames 2376-2395: a smile and a head turn (the main job's edit range).
std::vector<int> shot_frames() {
  std::vector<int> frames;
  for (int f = 2376; f <= 2395; ++f) frames.push_back(f);
  return frames;
}

// The frame resampled horizontally to round(width / aspect) pixels, each `aspect` as wide as
// tall (so the picture shows the same face), its header saying so.
Image with_pixel_aspect_of(const Image& frame, double aspect) {
  const int width = static_cast<int>(std::lround(frame.display_window.width / aspect));
  const int channels = frame.channel_count();
  const cv::Mat from(frame.data_window.height, frame.data_window.width, CV_32FC(channels),
                     const_cast<float*>(frame.pixels.data()));
  cv::Mat to;
  cv::resize(from, to, cv::Size(width, frame.data_window.height), 0, 0,
             width < frame.data_window.width ? cv::INTER_AREA : cv::INTER_LINEAR);
  Image out = frame;
  out.display_window = out.data_window = {0, 0, width, frame.data_window.height};
  out.pixel_aspect = static_cast<float>(aspect);
  out.pixels.assign(to.ptr<float>(0), to.ptr<float>(0) + to.total() * channels);
  return out;
}

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

// The square shot and the anamorphic one, tracked once for all the tests.
class AnamorphicFranck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    const FrameSequence franck((test::data_cache() / "footage/franck/franck.####.exr").string());
    const FrameSequence anamorphic((dir_->path() / "anamorphic.####.exr").string());
    for (int f : shot_frames())
      write_image(anamorphic.path(f), with_pixel_aspect_of(read_image(franck.path(f)), kAspect));
    square_ = new LandmarkTrack(track_sequence(franck, shot_frames(), {}));
    honoured_ = new LandmarkTrack(track_sequence(anamorphic, shot_frames(), {}));
    // The aspect ignored (the tracker before issue 15): the same frames said to be square.
    LandmarkTracker tracker;
    ignored_ = new LandmarkTrack(*honoured_);
    ignored_->pixel_aspect = 1;
    ignored_->frames.clear();
    for (int f : shot_frames()) {
      Image frame = read_image(anamorphic.path(f));
      frame.pixel_aspect = 1;
      ignored_->frames.push_back(tracker.track(frame, f));
    }
  }
  static void TearDownTestSuite() {
    delete square_;
    delete honoured_;
    delete ignored_;
    delete dir_;
  }

  // Per point of every frame both tracks have: the distance between the square track's
  // point and the anamorphic track's, its x brought back to square pixels (times the aspect).
  static std::vector<double> distances(const LandmarkTrack& anamorphic) {
    std::vector<double> out;
    for (const LandmarkFrame& a : anamorphic.frames) {
      const LandmarkFrame* s = square_->find(a.frame);
      if (!s || s->points.cols() == 0 || a.points.cols() == 0) continue;
      Eigen::Matrix2Xd back = a.points;
      back.row(0) *= kAspect;
      for (Eigen::Index k = 0; k < back.cols(); ++k)
        out.push_back((back.col(k) - s->points.col(k)).norm());
    }
    return out;
  }
  static double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  }

  static test::TempDir* dir_;
  static LandmarkTrack* square_;
  static LandmarkTrack* honoured_;
  static LandmarkTrack* ignored_;
};
test::TempDir* AnamorphicFranck::dir_ = nullptr;
LandmarkTrack* AnamorphicFranck::square_ = nullptr;
LandmarkTrack* AnamorphicFranck::honoured_ = nullptr;
LandmarkTrack* AnamorphicFranck::ignored_ = nullptr;

TEST_F(AnamorphicFranck, TrackStatesTheAspectAndItsPointsDivideBackOntoTheSquareTrack) {
  EXPECT_EQ(square_->pixel_aspect, 1.0);
  EXPECT_EQ(honoured_->pixel_aspect, kAspect);
  EXPECT_EQ(honoured_->image_width, 480);
  EXPECT_EQ(honoured_->image_height, 288);
  for (const LandmarkFrame& frame : honoured_->frames)
    EXPECT_EQ(frame.points.cols(), 68) << "frame " << frame.frame << " lost";
  const std::vector<double> honoured = distances(*honoured_), ignored = distances(*ignored_);
  ASSERT_EQ(honoured.size(), 20u * 68u);
  const double honoured_median = median(honoured), ignored_median = median(ignored);
  const double honoured_mean =
      std::accumulate(honoured.begin(), honoured.end(), 0.0) / static_cast<double>(honoured.size());
  const double ignored_mean =
      std::accumulate(ignored.begin(), ignored.end(), 0.0) / static_cast<double>(ignored.size());
  std::printf("landmarks vs the square track (square px): aspect honoured median %.3f mean %.3f; "
              "ignored median %.3f mean %.3f (%zu points)\n",
              honoured_median, honoured_mean, ignored_median, ignored_mean, ignored.size());
  // Stretched and squared again, the frame is franck blurred by two resamplings: the
  // predictor's answer on it moves by about its own frame-to-frame jitter.
  EXPECT_LE(honoured_median, 1.0);
  EXPECT_LE(honoured_mean, 1.5);
}

// The fit of a track, with the reprojection RMS in square pixels (x residuals times the
// aspect) so that the square and anamorphic shots compare like for like.
struct ShotFit {
  FitResult result;
  double rms_frame_px = 0;
  double rms_square_px = 0;
};
ShotFit fit_of(const LandmarkTrack& track) {
  ShotFit out;
  out.result = fit_shot(model(), track);
  double frame = 0, square = 0;
  int count = 0;
  for (const FitFrame& f : out.result.frames) {
    const LandmarkFrame* record = track.find(f.frame);
    if (!record || record->points.cols() == 0) continue;
    Eigen::Matrix2Xd r =
        project(f.pose, model().vertices(f.beta, out.result.gamma, f.landmark_vertices)) -
        record->points;
    frame += r.colwise().squaredNorm().sum();
    r.row(0) *= track.pixel_aspect;
    square += r.colwise().squaredNorm().sum();
    count += static_cast<int>(r.cols());
  }
  out.rms_frame_px = std::sqrt(frame / count);
  out.rms_square_px = std::sqrt(square / count);
  return out;
}

// The fitted identity's face, width over height: the jaw's widest span (iBUG 0 to 16) over
// the height from the brows' middle (21, 22) to the chin (8), on its neutral expression.
double face_width_over_height(const FitResult& fit) {
  const Eigen::Matrix3Xd shape = model().shape(model().neutral_expression(), fit.gamma);
  const auto at = [&](int k) -> Eigen::Vector3d {
    return shape.col(model().landmarks_ibug68()[static_cast<size_t>(k)]);
  };
  const double width = (at(0) - at(16)).head<2>().norm();
  const double height = (0.5 * (at(21) + at(22)) - at(8)).head<2>().norm();
  return width / height;
}

TEST_F(AnamorphicFranck, FitOfTheAnamorphicShotMatchesTheSquareShotsPoseAndError) {
  const ShotFit square = fit_of(*square_), honoured = fit_of(*honoured_), ignored = fit_of(*ignored_);
  double honoured_yaw = 0, honoured_roll = 0, ignored_yaw = 0, ignored_roll = 0;
  ASSERT_EQ(honoured.result.frames.size(), square.result.frames.size());
  for (size_t t = 0; t < square.result.frames.size(); ++t) {
    const Pose &s = square.result.frames[t].pose, &h = honoured.result.frames[t].pose,
               &i = ignored.result.frames[t].pose;
    EXPECT_EQ(h.pixel_aspect, kAspect);
    EXPECT_EQ(i.pixel_aspect, 1.0);
    honoured_yaw = std::max(honoured_yaw, std::abs(h.yaw_degrees - s.yaw_degrees));
    honoured_roll = std::max(honoured_roll, std::abs(h.roll_degrees - s.roll_degrees));
    ignored_yaw = std::max(ignored_yaw, std::abs(i.yaw_degrees - s.yaw_degrees));
    ignored_roll = std::max(ignored_roll, std::abs(i.roll_degrees - s.roll_degrees));
  }
  std::printf("reprojection RMS (square px): square shot %.3f, aspect honoured %.3f (%.3f frame "
              "px), ignored %.3f (%.3f frame px)\n",
              square.rms_square_px, honoured.rms_square_px, honoured.rms_frame_px,
              ignored.rms_square_px, ignored.rms_frame_px);
  std::printf("largest pose difference from the square shot: honoured yaw %.2f roll %.2f deg; "
              "ignored yaw %.2f roll %.2f deg\n",
              honoured_yaw, honoured_roll, ignored_yaw, ignored_roll);
  const double square_ratio = face_width_over_height(square.result),
               honoured_ratio = face_width_over_height(honoured.result),
               ignored_ratio = face_width_over_height(ignored.result);
  std::printf("fitted face width / height: square shot %.3f, aspect honoured %.3f, ignored %.3f\n",
              square_ratio, honoured_ratio, ignored_ratio);
  EXPECT_NEAR(honoured_ratio, square_ratio, 0.02 * square_ratio);  // the same person
  EXPECT_NEAR(honoured.rms_square_px, square.rms_square_px, 0.1 * square.rms_square_px);
  EXPECT_LE(honoured_yaw, 2.0);
  EXPECT_LE(honoured_roll, 2.0);
  // The fit's own residual_px is the RMS in the frame's pixels.
  const FitSidecar sidecar = to_sidecar(honoured.result, model(), *honoured_, {});
  EXPECT_EQ(sidecar.pixel_aspect, kAspect);
}

TEST(PixelAspectTest, APoseWithAnAspectProjectsTheSquarePoseDividedInX) {
  Pose square;
  square.pitch_degrees = 5, square.yaw_degrees = -20, square.roll_degrees = 8;
  square.scale = 12.5, square.translation = {300, 150};
  const Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Random(3, 20) * 8;
  const Pose wide = with_pixel_aspect(square, kAspect);
  EXPECT_EQ(wide.pixel_aspect, kAspect);
  Eigen::Matrix2Xd expected = project(square, points);
  expected.row(0) /= kAspect;
  EXPECT_LT((project(wide, points) - expected).cwiseAbs().maxCoeff(), 1e-12);
  // Square pixels: the very same numbers.
  EXPECT_EQ(project(with_pixel_aspect(square, 1.0), points), project(square, points));
}

LandmarkTrack small_track(double aspect) {
  LandmarkTrack track = test::one_frame_track(270, 288);
  track.pixel_aspect = aspect;
  return track;
}

TEST(PixelAspectTest, TrackRoundTripsItsAspectAndASquareTrackWritesNone) {
  test::TempDir dir;
  const std::string path = (dir / "a.landmarks.json").string();
  write_landmark_track(path, small_track(kAspect));
  EXPECT_THAT(test::file_bytes(path), HasSubstr("\"pixel_aspect\": 0.75"));
  EXPECT_EQ(read_landmark_track(path).pixel_aspect, kAspect);
  write_landmark_track(path, small_track(1.0));
  EXPECT_THAT(test::file_bytes(path), ::testing::Not(HasSubstr("pixel_aspect")));
  EXPECT_EQ(read_landmark_track(path).pixel_aspect, 1.0);
}

TEST(PixelAspectTest, TrackAspectsOutsideAQuarterToFourAreRefused) {
  nlohmann::json valid = {{"schema", "mien.landmarks"}, {"version", 1},       {"point_count", 68},
                          {"image_size", {270, 288}},   {"source", "test"}, {"frames", nlohmann::json::array()}};
  for (const nlohmann::json& bad : {nlohmann::json(0.0), nlohmann::json(100.0), nlohmann::json(-1.0),
                                    nlohmann::json(nullptr), nlohmann::json("wide")}) {
    nlohmann::json doc = valid;
    doc["pixel_aspect"] = bad;
    const Error error = test::refusal(doc.dump(), [](const std::string& p) { read_landmark_track(p); });
    EXPECT_EQ(error.context().field, "pixel_aspect") << bad;
  }
  test::TempDir dir;
  for (double bad : {0.0, std::numeric_limits<double>::quiet_NaN(), 100.0})
    EXPECT_THROW(write_landmark_track((dir / "b.json").string(), small_track(bad)), Error) << bad;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.json"));
}

FitSidecar small_fit(double aspect) {
  FitSidecar fit;
  fit.model.name = "test";
  fit.model.expression_modes = 2;
  fit.model.identity_modes = 2;
  fit.landmarks.path = "a.landmarks.json";
  fit.first_frame = fit.last_frame = 7;
  fit.image_width = 270;
  fit.image_height = 288;
  fit.pixel_aspect = aspect;
  fit.gamma = Eigen::Vector2d(1, 0.5);
  FitFrame frame;
  frame.frame = 7;
  frame.beta = Eigen::Vector2d(1, 0.25);
  frame.pose = with_pixel_aspect(Pose{1, 2, 3, 10, {135, 144}}, aspect);
  fit.frames.push_back(frame);
  fit.stop_reason = "test";
  return fit;
}

TEST(PixelAspectTest, FitSidecarRoundTripsItsAspectOntoEveryPose) {
  test::TempDir dir;
  const std::string path = (dir / "a.fit.json").string();
  write_fit_sidecar(path, small_fit(kAspect));
  const FitSidecar back = read_fit_sidecar(path);
  EXPECT_EQ(back.pixel_aspect, kAspect);
  EXPECT_EQ(back.frames[0].pose.pixel_aspect, kAspect);
  EXPECT_EQ(back.frames[0].pose.translation, small_fit(kAspect).frames[0].pose.translation);
  write_fit_sidecar(path, small_fit(1.0));
  EXPECT_THAT(test::file_bytes(path), ::testing::Not(HasSubstr("pixel_aspect")));
  EXPECT_EQ(read_fit_sidecar(path).frames[0].pose.pixel_aspect, 1.0);
}

TEST(PixelAspectTest, FitAspectsOutsideAQuarterToFourOrDisagreeingPosesAreRefused) {
  test::TempDir dir;
  const std::string path = (dir / "a.fit.json").string();
  write_fit_sidecar(path, small_fit(kAspect));
  const nlohmann::json valid = nlohmann::json::parse(test::file_bytes(path));
  for (const nlohmann::json& bad : {nlohmann::json(0.0), nlohmann::json(100.0), nlohmann::json(nullptr)}) {
    nlohmann::json doc = valid;
    doc["pixel_aspect"] = bad;
    const Error error = test::refusal(doc.dump(), [](const std::string& p) { read_fit_sidecar(p); });
    EXPECT_EQ(error.context().field, "pixel_aspect") << bad;
  }
  for (double bad : {0.0, std::numeric_limits<double>::quiet_NaN(), 100.0}) {
    FitSidecar fit = small_fit(kAspect);
    fit.pixel_aspect = bad;
    EXPECT_THROW(write_fit_sidecar((dir / "b.json").string(), fit), Error) << bad;
  }
  FitSidecar mixed = small_fit(kAspect);
  mixed.frames[0].pose.pixel_aspect = 1;
  try {
    write_fit_sidecar((dir / "b.json").string(), mixed);
    ADD_FAILURE() << "a pose of another aspect was written";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 7);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "b.json"));
}

TEST(PixelAspectTest, AFrameWithAnAbsurdPixelAspectIsRefusedNamingFileAndFrame) {
  Image frame;
  for (float bad : {0.0f, std::numeric_limits<float>::quiet_NaN(), 100.0f}) {
    frame.pixel_aspect = bad;
    try {
      track_pixel_aspect(frame, "shot.0012.exr", 12);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.context().file, "shot.0012.exr");
      EXPECT_EQ(error.context().frame, 12);
    }
  }
  frame.pixel_aspect = 0.914f;  // the phone clip's: the header's float, said in six digits
  EXPECT_EQ(track_pixel_aspect(frame, "shot.0012.exr", 12), 0.914);
}

}  // namespace
}  // namespace mien
