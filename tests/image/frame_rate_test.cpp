// The shot's frame rate travelling with the data (issue 15): the EXR header's framesPerSecond,
// the landmark track's and the fit's optional frame_rate (round trips, refusals), a rate that
// changes inside one sequence refused naming the frame, and the retime's limits in seconds
// converted with it: a 50 fps copy of franck 2376-2455 (the same frames, the header saying 50)
// retimes with twice the frame limits of the 25 fps shot, whose retime stays as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mien/base/error.hpp"
#include "mien/edit/retime.hpp"
#include "mien/fit/fit.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/stage/track_stage.hpp"
#include "mien/track/landmark_tracker.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using Json = nlohmann::json;

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

FrameSequence franck() {
  return FrameSequence((test::data_cache() / "footage/franck/franck.####.exr").string());
}

// Copies of franck's frames whose headers state `rates[i]` (nullopt: no rate).
FrameSequence copies_at(const test::TempDir& dir, const std::vector<int>& frames,
                        const std::vector<std::optional<FrameRateRatio>>& rates) {
  const FrameSequence out((dir / "copy.####.exr").string());
  for (size_t i = 0; i < frames.size(); ++i) {
    Image image = read_image(franck().path(frames[i]));
    image.frames_per_second = rates[std::min(i, rates.size() - 1)];
    write_image(out.path(frames[i]), image);
  }
  return out;
}

TEST(FrameRateTest, ExrHeaderKeepsTheRationalRateUnderOpenExrsName) {
  test::TempDir dir;
  Image image = read_image(franck().path(1));
  // The data script writes the clip's rate into every frame, as mien seq convert does.
  ASSERT_TRUE(image.frames_per_second) << "the data script's frames state no rate";
  EXPECT_EQ(image.frames_per_second->numerator, 25);
  EXPECT_EQ(image.frames_per_second->denominator, 1);
  image.frames_per_second = FrameRateRatio{30000, 1001};
  write_image((dir / "ntsc.exr").string(), image);
  const ImageHeader header = read_image_header((dir / "ntsc.exr").string());
  ASSERT_TRUE(header.frames_per_second);
  EXPECT_EQ(header.frames_per_second->numerator, 30000);  // exact, not 29.97
  EXPECT_EQ(header.frames_per_second->denominator, 1001);
  EXPECT_EQ(read_image((dir / "ntsc.exr").string()).frames_per_second->numerator, 30000);
  // OpenEXR's standard attribute (ImfStandardAttributes.h: framesPerSecond, a rational).
  EXPECT_THAT(test::file_bytes(dir / "ntsc.exr"),
              HasSubstr(std::string("framesPerSecond\0rational", 24)));
  image.frames_per_second.reset();
  write_image((dir / "none.exr").string(), image);
  EXPECT_FALSE(read_image_header((dir / "none.exr").string()).frames_per_second);
  EXPECT_THAT(test::file_bytes(dir / "none.exr"), Not(HasSubstr("PerSecond")));
  // 50/2 and 25/1 are one rate.
  EXPECT_EQ((FrameRateRatio{50, 2}), (FrameRateRatio{25, 1}));
  EXPECT_NE((FrameRateRatio{25, 1}), (FrameRateRatio{30, 1}));
}

LandmarkTrack small_track(std::optional<double> rate) {
  LandmarkTrack track = test::one_frame_track(360, 288);
  track.frame_rate = rate;
  return track;
}

TEST(FrameRateTest, TrackStatesTheRateOnlyWhenKnownAndOldTracksReadBackByteForByte) {
  test::TempDir dir;
  const std::string path = (dir / "a.landmarks.json").string();
  const double ntsc = 30000.0 / 1001.0;
  write_landmark_track(path, small_track(ntsc));
  EXPECT_THAT(test::file_bytes(path), HasSubstr("\"frame_rate\": 29.97002997002997"));
  ASSERT_TRUE(read_landmark_track(path).frame_rate);
  EXPECT_EQ(*read_landmark_track(path).frame_rate, ntsc);  // the double, bit for bit
  // Unknown: no field, and a track written before the field existed reads and writes back
  // to the same bytes.
  write_landmark_track(path, small_track(std::nullopt));
  const std::string before = test::file_bytes(path);
  EXPECT_THAT(before, Not(HasSubstr("frame_rate")));
  const LandmarkTrack back = read_landmark_track(path);
  EXPECT_FALSE(back.frame_rate);
  write_landmark_track((dir / "b.landmarks.json").string(), back);
  EXPECT_EQ(test::file_bytes(dir / "b.landmarks.json"), before);
}

TEST(FrameRateTest, NanNegativeOrZeroRateInATrackIsRefusedNamingFileAndField) {
  Json valid = {{"schema", "mien.landmarks"}, {"version", 1},       {"point_count", 68},
                {"image_size", {360, 288}},   {"source", "test"}, {"frames", Json::array()}};
  for (const Json& bad : {Json(-25.0), Json(0), Json(nullptr), Json("25"), Json(-1e-300)}) {
    Json doc = valid;
    doc["frame_rate"] = bad;  // null is what nlohmann writes for a NaN
    const Error error = test::refusal(doc.dump(), read_landmark_track);
    EXPECT_EQ(error.context().field, "frame_rate") << bad;
  }
  test::TempDir dir;
  for (double bad : {std::nan(""), -25.0, std::numeric_limits<double>::infinity()}) {
    try {
      write_landmark_track((dir / "t.json").string(), small_track(bad));
      ADD_FAILURE() << "wrote a track at " << bad << " fps";
    } catch (const Error& error) {
      EXPECT_EQ(error.context().field, "frame_rate");
      EXPECT_EQ(error.context().file, (dir / "t.json").string());
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "t.json")) << "nothing written";
  }
}

TEST(FrameRateTest, ARateThatChangesInsideTheSequenceIsRefusedNamingTheFrame) {
  test::TempDir dir;
  const std::vector<int> frames = {1, 2, 3};
  const FrameSequence changing = copies_at(dir, frames, {FrameRateRatio{25, 1}, FrameRateRatio{50, 2},
                                                         FrameRateRatio{30, 1}});
  try {
    track_sequence(changing, frames, {});
    ADD_FAILURE() << "a track of 25, 25 and 30 fps frames was made";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 3);  // 50/2 is 25: frame 2 agrees
    EXPECT_EQ(error.context().file, changing.path(3));
    EXPECT_EQ(error.context().field, "FramesPerSecond");
    EXPECT_THAT(error.message(), HasSubstr("30/1"));
  }
  test::TempDir other;
  const FrameSequence half_stated = copies_at(other, frames, {FrameRateRatio{25, 1}, std::nullopt});
  try {
    track_sequence(half_stated, frames, {});
    ADD_FAILURE() << "a track of frames with and without a rate was made";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 2);
  }
  test::TempDir zero;
  const FrameSequence broken = copies_at(zero, {1}, {FrameRateRatio{0, 1}});
  try {
    track_sequence(broken, {1}, {});
    ADD_FAILURE() << "a 0 fps header was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 1);
    EXPECT_EQ(error.context().field, "FramesPerSecond");
  }
}

TEST(FrameRateTest, LimitsInSecondsBecomeFramesAtTheShotsRate) {
  const RetimeOptions defaults;
  // Unknown: 25 fps assumed, today's frames, and a warning naming the assumption and --fps.
  const RetimeLimits unknown = retime_limits(defaults, std::nullopt);
  EXPECT_EQ(unknown.frame_rate, 25.0);
  EXPECT_EQ(unknown.frame_rate_source, FrameRateSource::assumed);
  EXPECT_EQ(unknown.dtw.band, 50);
  EXPECT_EQ(unknown.dtw.max_step, 6);
  EXPECT_EQ(unknown.dtw.max_hold, 11);  // shown 12 times: 0.48 s
  ASSERT_EQ(unknown.warnings.size(), 1u);
  EXPECT_THAT(unknown.warnings[0], HasSubstr("assume 25 fps"));
  EXPECT_THAT(unknown.warnings[0], HasSubstr("--fps"));
  const RetimeLimits stated = retime_limits(defaults, 25.0);
  EXPECT_EQ(stated.frame_rate_source, FrameRateSource::fit);
  EXPECT_TRUE(stated.warnings.empty());
  EXPECT_EQ(stated.dtw.max_hold, 11);
  const RetimeLimits fifty = retime_limits(defaults, 50.0);
  EXPECT_EQ(fifty.dtw.band, 100);
  EXPECT_EQ(fifty.dtw.max_step, 12);
  EXPECT_EQ(fifty.dtw.max_hold, 23);  // shown 24 times: 0.48 s
  const RetimeLimits ntsc = retime_limits(defaults, 30000.0 / 1001.0);
  EXPECT_EQ(ntsc.dtw.band, 60);     // 59.94
  EXPECT_EQ(ntsc.dtw.max_step, 7);  // 7.19
  EXPECT_EQ(ntsc.dtw.max_hold, 13);  // 14.39 shown: 14 × 33.4 ms = 0.47 s
  // --fps overrides the fit's; frames given win over their durations.
  RetimeOptions given;
  given.frame_rate = 50;
  given.max_hold_frames = 4;
  const RetimeLimits mixed = retime_limits(given, 25.0);
  EXPECT_EQ(mixed.frame_rate_source, FrameRateSource::option);
  EXPECT_EQ(mixed.dtw.band, 100);
  EXPECT_EQ(mixed.dtw.max_hold, 4);
  // Constructed from DtwOptions (the trade-off bench, the older tests): frames as given.
  DtwOptions wide;
  wide.band = wide.max_step = wide.max_hold = 30;
  const RetimeLimits as_given = retime_limits(RetimeOptions(wide), 50.0);
  EXPECT_EQ(as_given.dtw.band, 30);
  EXPECT_EQ(as_given.dtw.max_step, 30);
  EXPECT_EQ(as_given.dtw.max_hold, 30);
  // 240 fps slow motion: 0.48 s is 115 frames (114 holds), beyond the DTW's 100: clamped, said.
  const RetimeLimits slow = retime_limits(defaults, 240.0);
  EXPECT_EQ(slow.dtw.max_hold, 100);
  EXPECT_EQ(slow.dtw.max_step, 58);
  ASSERT_EQ(slow.warnings.size(), 1u);
  EXPECT_THAT(slow.warnings[0], HasSubstr("max_hold"));
  // A band of some seconds is never the identity map's 0; a band of 0 s is.
  RetimeOptions narrow;
  narrow.seconds.band = 0.01;
  EXPECT_EQ(retime_limits(narrow, 25.0).dtw.band, 1);
  narrow.seconds.band = 0;
  EXPECT_EQ(retime_limits(narrow, 25.0).dtw.band, 0);
  // Refusals name the option.
  RetimeOptions bad;
  bad.frame_rate = -50;
  EXPECT_THROW(retime_limits(bad, std::nullopt), Error);
  bad = RetimeOptions{};
  bad.seconds.max_hold = std::nan("");
  try {
    retime_limits(bad, 25.0);
    ADD_FAILURE() << "a NaN hold was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "max_hold_seconds");
  }
  // A limit in frames wins over its duration; outside the DTW's range it is refused, naming
  // the DTW's field. (RetimeOptions once also held a DtwOptions whose band, max_step and
  // max_hold were not read, a third way to state a limit, refused by validate(); the field is
  // gone and each limit is stated as a duration or in frames.)
  bad = RetimeOptions{};
  bad.band_frames = 20;
  EXPECT_EQ(retime_limits(bad, 25.0).dtw.band, 20);
  bad.max_hold_frames = 101;
  try {
    retime_limits(bad, 25.0);
    ADD_FAILURE() << "a hold of 101 frames was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "max_hold");
  }
}

// The longest run of one source frame in a retime's map (output frames).
int longest_hold(const RetimeSidecar& retime) {
  int longest = 1, run = 1;
  for (size_t t = 1; t < retime.frames.size(); ++t) {
    run = retime.frames[t].source_position == retime.frames[t - 1].source_position ? run + 1 : 1;
    longest = std::max(longest, run);
  }
  return longest;
}

// franck 2376-2455 (the rise of the main job's smile and its peak at 2449), copied with
// framesPerSecond 50/1, tracked and fitted once for the tests below.
class Franck50Fps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    std::vector<int> frames;
    for (int f = 2376; f <= 2455; ++f) frames.push_back(f);
    const FrameSequence fifty = copies_at(*dir_, frames, {FrameRateRatio{50, 1}});
    track_ = new LandmarkTrack(track_sequence(fifty, frames, {}));
    fit_ = new FitSidecar(to_sidecar(fit_shot(model(), *track_), model(), *track_, {}));
  }
  static void TearDownTestSuite() {
    delete fit_;
    delete track_;
    delete dir_;
  }
  static EditSpec half_smile() {
    return parse_edit_spec(R"({"schema": "mien.edit", "version": 1, "edits": [
        {"type": "magnitude", "alpha": 0.5, "neutral_frame": 2376}]})",
                           "edit.json");
  }
  static test::TempDir* dir_;
  static LandmarkTrack* track_;
  static FitSidecar* fit_;
};
test::TempDir* Franck50Fps::dir_ = nullptr;
LandmarkTrack* Franck50Fps::track_ = nullptr;
FitSidecar* Franck50Fps::fit_ = nullptr;

TEST_F(Franck50Fps, TheRateGoesFromTheFramesThroughTheTrackIntoTheFitSidecar) {
  ASSERT_TRUE(track_->frame_rate);
  EXPECT_EQ(*track_->frame_rate, 50.0);
  ASSERT_TRUE(fit_->frame_rate);
  EXPECT_EQ(*fit_->frame_rate, 50.0);
  test::TempDir dir;
  write_fit_sidecar((dir / "a.fit.json").string(), *fit_);
  EXPECT_THAT(test::file_bytes(dir / "a.fit.json"), HasSubstr("\"frame_rate\": 50.0"));
  const FitSidecar back = read_fit_sidecar((dir / "a.fit.json").string());
  ASSERT_TRUE(back.frame_rate);
  EXPECT_EQ(*back.frame_rate, 50.0);
  write_fit_sidecar((dir / "b.fit.json").string(), back);
  EXPECT_EQ(test::file_bytes(dir / "b.fit.json"), test::file_bytes(dir / "a.fit.json"));
  // Without a rate (a fit made before the field): no field, the same bytes back.
  FitSidecar unknown = *fit_;
  unknown.frame_rate.reset();
  write_fit_sidecar((dir / "c.fit.json").string(), unknown);
  EXPECT_THAT(test::file_bytes(dir / "c.fit.json"), Not(HasSubstr("frame_rate")));
  write_fit_sidecar((dir / "d.fit.json").string(), read_fit_sidecar((dir / "c.fit.json").string()));
  EXPECT_EQ(test::file_bytes(dir / "d.fit.json"), test::file_bytes(dir / "c.fit.json"));
}

TEST_F(Franck50Fps, NanOrNegativeRateInAFitIsRefusedNamingFileAndField) {
  test::TempDir dir;
  write_fit_sidecar((dir / "a.fit.json").string(), *fit_);
  const Json valid = Json::parse(test::file_bytes(dir / "a.fit.json"));
  for (const Json& bad : {Json(-50.0), Json(0.0), Json(nullptr), Json(true)}) {
    Json doc = valid;
    doc["frame_rate"] = bad;
    const Error error = test::refusal(doc.dump(1), read_fit_sidecar);
    EXPECT_EQ(error.context().field, "frame_rate") << bad;
  }
  FitSidecar nan = *fit_;
  nan.frame_rate = std::nan("");
  try {
    write_fit_sidecar((dir / "nan.fit.json").string(), nan);
    ADD_FAILURE() << "a NaN frame rate was written";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "frame_rate");
    EXPECT_EQ(error.context().file, (dir / "nan.fit.json").string());
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "nan.fit.json"));
}

TEST_F(Franck50Fps, FiftyFramesPerSecondRetimeWithTwiceTheFrameLimits) {
  // The paper's DTW, whose holds and jumps have limits in frames (the smooth method's speeds
  // need no conversion).
  RetimeOptions paper;
  paper.method = RetimeMethod::paper;
  const RetimeSidecar at50 = retime_shot(*fit_, model(), half_smile(), paper);
  const Json& dtw50 = at50.edit.at("dtw");
  EXPECT_EQ(dtw50.at("frame_rate"), 50.0);
  EXPECT_EQ(dtw50.at("frame_rate_from"), "fit");
  EXPECT_EQ(dtw50.at("band"), 100);
  EXPECT_EQ(dtw50.at("max_step"), 12);
  EXPECT_EQ(dtw50.at("max_hold"), 23);
  // The same frames as a 25 fps shot that states no rate: today's limits, and the very map
  // the frame defaults gave before the limits were in seconds.
  FitSidecar unknown = *fit_;
  unknown.frame_rate.reset();
  const RetimeSidecar at25 = retime_shot(unknown, model(), half_smile(), paper);
  const Json& dtw25 = at25.edit.at("dtw");
  EXPECT_EQ(dtw25.at("frame_rate"), 25.0);
  EXPECT_EQ(dtw25.at("frame_rate_from"), "assumed");
  EXPECT_EQ(dtw25.at("band"), 50);
  EXPECT_EQ(dtw25.at("max_step"), 6);
  EXPECT_EQ(dtw25.at("max_hold"), 11);
  DtwOptions frames_before;  // band 50, max_step 6, max_hold 11
  const RetimeSidecar before = retime_shot(unknown, model(), half_smile(), frames_before);
  ASSERT_EQ(before.frames.size(), at25.frames.size());
  for (size_t t = 0; t < before.frames.size(); ++t)
    EXPECT_EQ(at25.frames[t].source_position, before.frames[t].source_position) << t;
  const int hold50 = longest_hold(at50), hold25 = longest_hold(at25);
  int jump50 = 0;
  for (size_t t = 1; t < at50.frames.size(); ++t)
    jump50 = std::max(jump50, at50.frames[t].source_before() - at50.frames[t - 1].source_before());
  std::printf("franck 2376-2455, alpha 0.5: longest hold %d frames at 50 fps (%.2f s), %d at 25 "
              "fps (%.2f s); largest step at 50 fps %d frames\n",
              hold50, hold50 / 50.0, hold25, hold25 / 25.0, jump50);
  EXPECT_LE(hold50, 24) << "0.48 s at 50 fps";
  EXPECT_LE(hold25, 12) << "0.48 s at 25 fps";
  EXPECT_LE(jump50, 12) << "0.24 s at 50 fps";
  // Measured: 12, twice the 6 frames 0.24 s is at 25 fps: the doubled limit is used.
  EXPECT_GT(jump50, 6) << "the 50 fps map steps no further than the 25 fps limits allow";
}

}  // namespace
}  // namespace mien
