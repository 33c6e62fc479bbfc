// Landmark tracks: JSON and .pts round trips, and every class of malformed input refused
// with a message that names the file, the frame and the field.
#include "mien/sidecar/landmark_track.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <functional>
#include <random>

#include "mien/base/error.hpp"
#include "mien/image/image_coordinates.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

LandmarkTrack example_track() {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-20.0, 400.0);
  LandmarkTrack track;
  track.image_width = 360;
  track.image_height = 288;
  track.source = "test";
  for (int f : {1, 2, 3, 5, 6}) {  // frame 4 missing
    LandmarkFrame frame;
    frame.frame = f;
    frame.points.resize(2, 68);
    for (Eigen::Index i = 0; i < frame.points.size(); ++i)
      frame.points.data()[i] = coordinate(random) / 3.0;
    frame.state = f == 1 ? TrackState::detected : TrackState::tracked;
    frame.face_confidence = 0.25 * f / 2.0;
    if (f == 2) frame.confidence = Eigen::VectorXd::LinSpaced(68, 0.0, 1.0);
    track.frames.push_back(frame);
  }
  LandmarkFrame lost;
  lost.frame = 7;
  lost.state = TrackState::lost;
  lost.points.resize(2, 0);
  track.frames.push_back(lost);
  return track;
}

Json example_json() {
  test::TempDir dir;
  write_landmark_track((dir / "t.json").string(), example_track());
  std::ifstream in(dir / "t.json");
  return Json::parse(in);
}

TEST(LandmarkTrackTest, JsonRoundTripIsBitForBit) {
  test::TempDir dir;
  const LandmarkTrack track = example_track();
  write_landmark_track((dir / "t.json").string(), track);
  const LandmarkTrack back = read_landmark_track((dir / "t.json").string());
  ASSERT_EQ(back.frames.size(), track.frames.size());
  EXPECT_EQ(back.point_count, 68);
  EXPECT_EQ(back.image_width, 360);
  EXPECT_EQ(back.source, "test");
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const auto &a = track.frames[i], &b = back.frames[i];
    EXPECT_EQ(a.frame, b.frame);
    ASSERT_EQ(a.points.cols(), b.points.cols());
    // A lost frame has no points and a null data pointer, which memcmp must not see (UBSan).
    if (a.points.size() > 0) {
      EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), sizeof(double) * a.points.size()), 0)
          << "frame " << a.frame;
    }
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.face_confidence, b.face_confidence);
    EXPECT_EQ(a.confidence.has_value(), b.confidence.has_value());
    if (a.confidence) {
      EXPECT_EQ(*a.confidence, *b.confidence);
    }
  }
  EXPECT_EQ(back.find(4), nullptr);
  ASSERT_NE(back.find(5), nullptr);
  EXPECT_EQ(back.find(5)->frame, 5);
}

TEST(LandmarkTrackTest, PtsSequenceRoundTripsThroughJson) {
  test::TempDir dir;
  const LandmarkTrack track = example_track();
  const FrameSequence pts((dir / "shot.####.pts").string());
  write_pts_sequence(pts, track);
  EXPECT_FALSE(std::filesystem::exists(pts.path(7))) << "a lost frame has no points to write";
  const LandmarkTrack back = read_pts_sequence(pts, 360, 288);
  ASSERT_EQ(back.frames.size(), 5u);
  for (size_t i = 0; i < back.frames.size(); ++i)
    EXPECT_LT((back.frames[i].points - track.frames[i].points).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LandmarkTrackTest, PtsCoordinatesAreOneBasedPixelCentres) {
  test::TempDir dir;
  std::ofstream(dir / "a.pts") << "version: 1\nn_points: 2\n{\n1 1\n360.5 288\n}\n";
  const Eigen::Matrix2Xd points = read_pts((dir / "a.pts").string());
  EXPECT_EQ(points.col(0), Eigen::Vector2d(0.5, 0.5));  // the centre of the top-left pixel
  EXPECT_EQ(points.col(1), Eigen::Vector2d(360.0, 287.5));
  EXPECT_EQ(from_pixel_index({0, 0}), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(to_ofx_canonical({10, 8}, 288, 2.0), Eigen::Vector2d(20, 280));
  EXPECT_EQ(from_ofx_canonical(to_ofx_canonical({10, 8}, 288, 2.0), 288, 2.0),
            Eigen::Vector2d(10, 8));
}

TEST(LandmarkTrackTest, PtsPointCountTakesTheSpacingOfThe300WFiles) {
  test::TempDir dir;
  for (const std::string count_line : {"n_points:  2", "n_points:2", "n_points:\t2  "}) {
    std::ofstream(dir / "a.pts") << "version: 1\n" << count_line << "\n{\n1 1\n2 2\n}\n";
    EXPECT_EQ(read_pts((dir / "a.pts").string()).cols(), 2) << count_line;
  }
}

TEST(LandmarkTrackTest, MalformedPtsFilesAreRefusedNamingTheLine) {
  test::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"version: 2\nn_points: 1\n{\n1 1\n}\n", "expected 'version: 1'"},
      {"version: 1\nn_points: x\n{\n1 1\n}\n", "n_points"},
      // n_points is a checked integer: what sscanf's %d let through is refused.
      {"version: 1\nn_points: 4294967297\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: +1\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: -1\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 0\n{\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 01\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 1.0\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 1e0\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 0x1\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 1 1\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 100001\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points:\n{\n1 1\n}\n", "from 1 to 100000 in plain digits"},
      {"version: 1\nn_points: 2\n{\n1 1\n}\n", "'}' after 1 of 2 points"},
      {"version: 1\nn_points: 2\n{\n1 1\n", "file ends after 1 of 2 points"},
      {"version: 1\nn_points: 1\n{\n1 one\n}\n", "expected two numbers"},
      {"version: 1\nn_points: 1\n{\n1 2 3\n}\n", "expected two numbers"},
      {"version: 1\nn_points: 1\n{\n1 nan\n}\n", "not finite"},
      {"version: 1\nn_points: 1\n{\n1 2\n}\nmore\n", "unexpected text"},
  };
  for (const auto& [text, message] : cases) {
    std::ofstream(dir / "bad.pts") << text;
    try {
      read_pts((dir / "bad.pts").string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& error) {
      EXPECT_THAT(error.what(), HasSubstr(message)) << text;
      EXPECT_THAT(error.context().field, HasSubstr("line ")) << text;
    }
  }
}

TEST(LandmarkTrackTest, PtsSequenceWithAPointCountChangeNamesTheFrame) {
  test::TempDir dir;
  const FrameSequence pts((dir / "s.####.pts").string());
  write_pts(pts.path(1), Eigen::Matrix2Xd::Ones(2, 68));
  write_pts(pts.path(2), Eigen::Matrix2Xd::Ones(2, 66));
  try {
    read_pts_sequence(pts, 10, 10);
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 2);
    EXPECT_THAT(error.what(), HasSubstr("66 points, earlier frames have 68"));
  }
}

TEST(LandmarkTrackTest, EveryMalformedJsonClassGetsItsOwnMessage) {
  const std::vector<test::JsonDamage> cases = {
      {"wrong schema",
       [](Json& j) { j["schema"] = "mien.fit"; },
       {},
       "schema",
       "expected 'mien.landmarks'"},
      {"wrong version",
       [](Json& j) { j["version"] = 2; },
       {},
       "version",
       "schema version 2, this build reads version 1"},
      {"missing field", [](Json& j) { j.erase("image_size"); }, {}, "image_size", "missing"},
      {"NaN point", [](Json& j) { j["frames"][1]["points"][3][1] = nullptr; }, 2,
       "frames[1].points[3][1]", "is null"},
      {"text point", [](Json& j) { j["frames"][1]["points"][3][0] = "12"; }, 2,
       "frames[1].points[3][0]", "expected a number"},
      {"point count", [](Json& j) { j["frames"][2]["points"].erase(0); }, 3, "frames[2].points",
       "has 67 points, the track has 68"},
      {"point shape", [](Json& j) { j["frames"][0]["points"][0] = {1.0}; }, 1,
       "frames[0].points[0]", "expected [x, y]"},
      {"repeated frame", [](Json& j) { j["frames"][1]["frame"] = 1; }, 1, "frames[1].frame",
       "appears twice"},
      {"unordered frame",
       [](Json& j) {
         j["frames"][2]["frame"] = 1;
         j["frames"][1]["frame"] = 3;
       },
       1, "frames[2].frame", "out of order"},
      {"confidence range", [](Json& j) { j["frames"][1]["confidence"][5] = 1.5; }, 2,
       "frames[1].confidence[5]", "must lie in [0, 1]"},
      {"confidence count", [](Json& j) { j["frames"][1]["confidence"].erase(0); }, 2,
       "frames[1].confidence", "has 67 values, expected 68"},
      {"lost with points", [](Json& j) { j["frames"][5]["points"] = Json::array(); }, 7,
       "frames[5]", "a lost frame carries no points"},
      {"unknown state", [](Json& j) { j["frames"][0]["state"] = "guessed"; }, 1, "frames[0].state",
       "is not one of"},
      {"point far outside the frame",  // x beyond 2W = 720: not of this image size
       [](Json& j) { j["frames"][1]["points"][3][0] = 1100.5; }, 2, "frames[1].points[3]",
       "(1100.500000, "},
      {"point far above the frame", [](Json& j) { j["frames"][4]["points"][0][1] = -289; }, 6,
       "frames[4].points[0]", "lies more than one frame size outside the 360x288 frame"},
      {"point model",
       [](Json& j) { j["point_count"] = 49; },
       {},
       "point_count",
       "must be 68 or 66"},
  };
  test::expect_each_refused(example_json(), cases,
                            [](const std::string& path) { read_landmark_track(path); });
}

TEST(LandmarkTrackTest, PointsOneFrameSizeOutsideAreAcceptedBeyondRefused) {
  // The limits themselves are accepted: a face partly out of the frame is a real track.
  Json json = example_json();
  json["frames"][0]["points"][0] = {-360.0, 576.0};
  json["frames"][0]["points"][1] = {720.0, -288.0};
  EXPECT_EQ(parse_landmark_track(json.dump(), "t.json").frames[0].points(0, 1), 720.0);
  // image_size [1, 1] is a valid size, but no face's landmarks lie within one pixel of it.
  json = example_json();
  json["image_size"] = {1, 1};
  try {
    parse_landmark_track(json.dump(), "one-pixel.json");
    ADD_FAILURE() << "image_size [1, 1] accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 1);
    EXPECT_THAT(error.what(), HasSubstr("outside the 1x1 frame of image_size"));
  }
}

TEST(LandmarkTrackTest, PtsSequenceOfAnotherSizeIsRefusedNamingTheFileAndPoint) {
  test::TempDir dir;
  const FrameSequence pts((dir / "s.####.pts").string());
  Eigen::Matrix2Xd points = Eigen::Matrix2Xd::Constant(2, 68, 100.0);
  points(0, 4) = 249.5;  // within 2W of a frame 125 wide (x <= 250), beyond it at 120 wide
  write_pts(pts.path(1), points);
  EXPECT_NO_THROW(read_pts_sequence(pts, 125, 100));
  try {
    read_pts_sequence(pts, 120, 100);  // a wrong --size
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, pts.path(1));
    EXPECT_EQ(error.context().field, "point 5");
    EXPECT_THAT(error.what(), HasSubstr("(250.000000, 100.500000) lies more than one frame size "
                                        "outside the 120x100 frame of --size"));
  }
}

TEST(LandmarkTrackTest, InvalidJsonSyntaxNamesTheFile) {
  test::TempDir dir;
  std::ofstream(dir / "t.json") << "{\"schema\": \"mien.landmarks\", ";
  try {
    read_landmark_track((dir / "t.json").string());
    FAIL();
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr("t.json: not valid JSON"));
  }
}

TEST(LandmarkTrackTest, NumberTooLargeForADoubleIsInvalidJsonNotACrash) {
  // Found by the landmarks fuzzer: nlohmann reports 1e999 as out_of_range, not parse_error.
  try {
    parse_landmark_track("{\"schema\": 1e999}", "big.json");
    FAIL();
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr("big.json: not valid JSON"));
  }
}

TEST(LandmarkTrackTest, NonFiniteValuesAreRefusedOnWrite) {
  test::TempDir dir;
  LandmarkTrack track = example_track();
  track.frames[2].points(1, 10) = std::nan("");
  try {
    write_landmark_track((dir / "t.json").string(), track);
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 3);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "t.json"));
}

}  // namespace
}  // namespace mien
