// Fit and retime sidecars: bit-for-bit round trips, strict validation of every malformed
// class with file, frame and field, and refusal of a fit made with another model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <random>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

using test::file_bytes;

Eigen::VectorXd random_vector(std::mt19937& random, int size) {
  std::normal_distribution<double> normal(0, 1);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = normal(random) / 3.0;
  return v;
}

FitSidecar example_fit() {
  std::mt19937 random(5);
  FitSidecar fit;
  fit.model.name = "mien-bilinear";
  fit.model.checksum = 0x727e5071;
  fit.model.expression_modes = 40;
  fit.model.identity_modes = 14;
  fit.landmarks.path = "shot.landmarks.json";
  fit.landmarks.checksum = 0x0badf00d;
  fit.first_frame = 1001;
  fit.last_frame = 1005;
  fit.image_width = 1920;
  fit.image_height = 1080;
  fit.options = {{"lambda_beta", 0.1},
                 {"lambda_1", 2.5},
                 {"weights", {{"brows", 0.5}, {"contour", 1}, {"other", 2}}},
                 {"max_iterations", 20}};
  fit.gamma = random_vector(random, 14);
  for (int f = 1001; f <= 1005; ++f) {
    FitFrame frame;
    frame.frame = f;
    frame.beta = random_vector(random, 40);
    frame.pose = {1.0 / 3, -12.25 + f * 1e-3, 0.1, 7.123456789012345, {960.5 + 1.0 / 7, 540.25}};
    frame.residual_px = 0.7 + 1e-9 * f;
    frame.pose_interpolated = f == 1003;
    fit.frames.push_back(frame);
  }
  for (int i = 1; i <= 2; ++i)
    for (const char* step : {"pose", "contour", "identity", "expression"})
      fit.energies.push_back({i, step, 100.0 / i, 60.0 / i, 1.0 / 3, 2.0 / 7, 0.125});
  fit.stop_reason = "relative decrease below 1e-06";
  return fit;
}

RetimeSidecar example_retime() {
  std::mt19937 random(6);
  RetimeSidecar retime;
  retime.model.name = "mien-bilinear";
  retime.model.checksum = 0x727e5071;
  retime.model.expression_modes = 40;
  retime.model.identity_modes = 14;
  retime.target_gamma = random_vector(random, 14);
  retime.fit.path = "shot.fit.json";
  retime.fit.checksum = 0x12345678;
  retime.edit = {{"magnitude", {{"alpha", 0.5}, {"frames", "1001-1005"}}}};
  retime.source_first = 1001;
  retime.source_last = 1005;
  retime.cost = 1.0 / 3;
  // Whole source frames and positions between them (quarters, halves), one frame flagged.
  for (int t = 1001; t <= 1005; ++t)
    retime.frames.push_back({t, 1001 + (t - 1001) * 0.75, random_vector(random, 40), t == 1002 ? std::optional(true) : std::nullopt});
  return retime;
}

template <typename Sidecar, typename Write>
Json as_json(const Sidecar& sidecar, Write write) {
  test::TempDir dir;
  write((dir / "s.json").string(), sidecar);
  std::ifstream in(dir / "s.json");
  return Json::parse(in);
}

using Case = test::JsonDamage;

TEST(SidecarTest, FitRoundTripIsBitForBit) {
  test::TempDir dir;
  const FitSidecar fit = example_fit();
  write_fit_sidecar((dir / "a.json").string(), fit);
  const FitSidecar back = read_fit_sidecar((dir / "a.json").string());
  EXPECT_EQ(back.gamma, fit.gamma);  // Eigen == compares every double exactly
  ASSERT_EQ(back.frames.size(), fit.frames.size());
  for (size_t i = 0; i < fit.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].beta, fit.frames[i].beta);
    EXPECT_EQ(back.frames[i].pose.yaw_degrees, fit.frames[i].pose.yaw_degrees);
    EXPECT_EQ(back.frames[i].pose.scale, fit.frames[i].pose.scale);
    EXPECT_EQ(back.frames[i].pose.translation, fit.frames[i].pose.translation);
    EXPECT_EQ(back.frames[i].residual_px, fit.frames[i].residual_px);
    EXPECT_EQ(back.frames[i].pose_interpolated, fit.frames[i].pose_interpolated);
  }
  ASSERT_EQ(back.energies.size(), 8u);
  EXPECT_EQ(back.energies[5].step, "contour");
  EXPECT_EQ(back.energies[5].identity_prior, 1.0 / 3);
  EXPECT_EQ(back.options, fit.options);
  EXPECT_EQ(back.model.checksum, 0x727e5071u);
  EXPECT_EQ(back.landmarks.checksum, 0x0badf00du);
  // And the bytes: writing what was read gives the same file.
  write_fit_sidecar((dir / "b.json").string(), back);
  EXPECT_EQ(file_bytes(dir / "a.json"), file_bytes(dir / "b.json"));
}

// The per-frame baseline gives each observed frame its own identity (issue 16): a frame's
// optional "gamma" round-trips exactly, and frames without one stay without one.
TEST(SidecarTest, AFitFindsEachOfItsFramesAndNoOther) {
  const FitSidecar fit = example_fit();
  for (int t = 1001; t <= 1005; ++t) {
    ASSERT_NE(fit.find(t), nullptr) << t;
    EXPECT_EQ(fit.find(t)->frame, t);
  }
  for (const int outside : {1000, 1006, -2'000'000'000, 2'000'000'000})
    EXPECT_EQ(fit.find(outside), nullptr);
  const FitSidecar empty;  // no frames at all
  EXPECT_EQ(empty.find(0), nullptr);
}

TEST(SidecarTest, PerFrameIdentitiesRoundTripAndStayOptional) {
  test::TempDir dir;
  std::mt19937 random(11);
  FitSidecar fit = example_fit();
  for (FitFrame& frame : fit.frames)
    if (!frame.pose_interpolated) frame.gamma = random_vector(random, 14);
  write_fit_sidecar((dir / "a.json").string(), fit);
  const Json written = Json::parse(file_bytes(dir / "a.json"));
  EXPECT_FALSE(written["frames"][2].contains("gamma")) << "frame 1003 has no landmarks";
  ASSERT_TRUE(written["frames"][3].contains("gamma"));
  const FitSidecar back = read_fit_sidecar((dir / "a.json").string());
  ASSERT_EQ(back.frames.size(), fit.frames.size());
  for (size_t i = 0; i < fit.frames.size(); ++i)
    EXPECT_EQ(back.frames[i].gamma, fit.frames[i].gamma) << "frame " << fit.frames[i].frame;
  EXPECT_EQ(back.frames[2].gamma.size(), 0);
  write_fit_sidecar((dir / "b.json").string(), back);
  EXPECT_EQ(file_bytes(dir / "a.json"), file_bytes(dir / "b.json"));
  // A file without any per-frame γ (every joint fit) reads with none.
  EXPECT_FALSE(as_json(example_fit(), write_fit_sidecar)["frames"][0].contains("gamma"));
}

TEST(SidecarTest, AModelReferenceIsTheModelByChecksumAndSizesNotByName) {
  ModelReference a{"mien-bilinear", 0x727e5071, 40, 14};
  ModelReference b = a;
  b.name = "/cache/models/default.mienmodel";
  EXPECT_TRUE(a.same_as(b));  // the name is a label
  for (const auto change : {+[](ModelReference& m) { m.checksum ^= 1; },
                            +[](ModelReference& m) { m.expression_modes = 39; },
                            +[](ModelReference& m) { m.identity_modes = 15; }}) {
    ModelReference other = a;
    change(other);
    EXPECT_FALSE(a.same_as(other)) << other.describe();
  }
  EXPECT_EQ(a.describe(), "'mien-bilinear' (crc32 727e5071, E=40, I=14)");
  a.name.clear();
  EXPECT_EQ(a.describe(), "(crc32 727e5071, E=40, I=14)");
  // The fit and the retime sidecars write the same record and read it back.
  EXPECT_EQ(as_json(example_fit(), write_fit_sidecar)["model"],
            as_json(example_retime(), write_retime_sidecar)["model"]);
}

TEST(SidecarTest, EveryMalformedFitClassGetsItsOwnMessage) {
  const std::vector<Case> cases = {
      {"wrong version",
       [](Json& j) { j["version"] = 3; },
       {},
       "version",
       "schema version 3, this build reads version 1"},
      {"wrong schema",
       [](Json& j) { j["schema"] = "mien.retime"; },
       {},
       "schema",
       "expected 'mien.fit'"},
      {"missing gamma", [](Json& j) { j.erase("gamma"); }, {}, "gamma", "missing"},
      {"no identity modes",
       [](Json& j) { j["model"]["identity_modes"] = 0; },
       {},
       "model.identity_modes",
       "must be positive"},
      {"model checksum not hex",
       [](Json& j) { j["model"]["checksum"] = "xyz"; },
       {},
       "model.checksum",
       ""},
      {"beta of 1e308 (finite, but no fit's)", [](Json& j) { j["frames"][2]["beta"][5] = 1e308; },
       1003, "frames[2].beta[5]", "beyond the ±1e6"},
      {"gamma of -2e6", [](Json& j) { j["gamma"][3] = -2e6; }, {}, "gamma[3]", "beyond the ±1e6"},
      {"frame 2^64-1 (was read as frame -1)",
       [](Json& j) { j["frames"][0]["frame"] = 18446744073709551615ull; },
       {},
       "frames[0].frame",
       "is out of range"},
      {"frame_range beyond int",
       [](Json& j) { j["frame_range"][1] = 4294967297ull; },
       {},
       "frame_range[1]",
       "is out of range"},
      {"missing pose field", [](Json& j) { j["frames"][3]["pose"].erase("scale"); }, 1004,
       "frames[3].pose.scale", "missing"},
      {"NaN beta", [](Json& j) { j["frames"][2]["beta"][7] = nullptr; }, 1003, "frames[2].beta[7]",
       "is null"},
      {"beta length", [](Json& j) { j["frames"][1]["beta"].erase(0); }, 1002, "frames[1].beta",
       "has 39 values, expected 40"},
      {"gamma length",
       [](Json& j) { j["gamma"].push_back(0.5); },
       {},
       "gamma",
       "has 15 values, expected 14"},
      {"frame outside range", [](Json& j) { j["frames"][4]["frame"] = 1006; }, 1006,
       "frames[4].frame", "lies outside frame_range 1001-1005"},
      {"frame missing", [](Json& j) { j["frames"].erase(2); }, 1004, "frames[2].frame",
       "frame 1003 is missing"},
      {"frame repeated", [](Json& j) { j["frames"][2]["frame"] = 1002; }, 1002, "frames[2].frame",
       "appears twice"},
      {"too few frames",
       [](Json& j) { j["frames"].erase(4); },
       {},
       "frames",
       "holds 4 frames, frame_range needs 5"},
      {"negative scale", [](Json& j) { j["frames"][0]["pose"]["scale"] = -1; }, 1001,
       "frames[0].pose.scale", "must be positive"},
      {"bad checksum",
       [](Json& j) { j["model"]["checksum"] = "xyz"; },
       {},
       "model.checksum",
       "not a checksum"},
      {"NaN option",
       [](Json& j) { j["options"]["lambda_1"] = nullptr; },
       {},
       "options.lambda_1",
       "is null"},
      {"bad energy",
       [](Json& j) { j["energies"][3]["total"] = "big"; },
       {},
       "energies[3].total",
       "expected a number"},
      // Found by the fit fuzzer: a size beyond int's range was cast to int (undefined behaviour).
      {"huge size",
       [](Json& j) { j["image_size"][1] = 2.88e90; },
       {},
       "image_size[1]",
       "expected an integer"},
      {"fractional range",
       [](Json& j) { j["frame_range"][0] = 1000.5; },
       {},
       "frame_range[0]",
       "expected an integer"},
      {"flag type", [](Json& j) { j["frames"][0]["pose_interpolated"] = 1; }, 1001,
       "frames[0].pose_interpolated", "expected true or false"},
      {"frame gamma length",
       [](Json& j) {
         j["frames"][1]["gamma"] = Json::array({0.5, 0.25});
       },
       1002, "frames[1].gamma", "has 2 values, expected 14"},
      {"frame gamma of 3e6",
       [](Json& j) {
         j["frames"][1]["gamma"] = j["gamma"];
         j["frames"][1]["gamma"][4] = 3e6;
       },
       1002, "frames[1].gamma[4]", "beyond the ±1e6"},
  };
  test::expect_each_refused(as_json(example_fit(), write_fit_sidecar), cases, read_fit_sidecar);
}

TEST(SidecarTest, FitFromAnotherModelIsRefused) {
  const FaceModel model = read_face_model(test::model_path("default").string());
  FitSidecar fit = example_fit();
  fit.model.checksum = model.checksum();
  fit.model.expression_modes = model.expression_modes();
  fit.model.identity_modes = model.identity_modes();
  EXPECT_NO_THROW(check_fit_matches_model(fit, model, "shot.fit.json"));
  fit.model.checksum ^= 1;
  try {
    check_fit_matches_model(fit, model, "shot.fit.json");
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "shot.fit.json");
    EXPECT_EQ(error.context().field, "model.checksum");
    EXPECT_THAT(error.message(), HasSubstr("fit the shot again with this model"));
  }
}

TEST(SidecarTest, NonFiniteFitIsRefusedOnWriteAndNothingIsWritten) {
  test::TempDir dir;
  FitSidecar fit = example_fit();
  write_fit_sidecar((dir / "f.json").string(), fit);
  const std::string before = file_bytes(dir / "f.json");
  fit.frames[2].beta(3) = std::numeric_limits<double>::infinity();
  try {
    write_fit_sidecar((dir / "f.json").string(), fit);
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 1003);
    EXPECT_EQ(error.context().field, "beta");
  }
  EXPECT_EQ(file_bytes(dir / "f.json"), before);
}

TEST(SidecarTest, RetimeRoundTripIsBitForBit) {
  test::TempDir dir;
  const RetimeSidecar retime = example_retime();
  write_retime_sidecar((dir / "a.json").string(), retime);
  const RetimeSidecar back = read_retime_sidecar((dir / "a.json").string());
  EXPECT_EQ(back.cost, retime.cost);
  EXPECT_EQ(back.target_gamma, retime.target_gamma);
  EXPECT_EQ(back.edit, retime.edit);
  ASSERT_EQ(back.frames.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(back.frames[i].frame, retime.frames[i].frame);
    EXPECT_EQ(back.frames[i].source_position, retime.frames[i].source_position);
    EXPECT_EQ(back.frames[i].flow_reaches, retime.frames[i].flow_reaches);
    EXPECT_EQ(back.frames[i].target_beta, retime.frames[i].target_beta);
  }
  write_retime_sidecar((dir / "b.json").string(), back);
  EXPECT_EQ(file_bytes(dir / "a.json"), file_bytes(dir / "b.json"));
}

TEST(SidecarTest, RetimeVersionOneReadsItsWholeSourceFramesAsPositions) {
  // A version 1 sidecar as the previous build wrote it: whole `source_frame`s, no reach flags.
  Json v1 = as_json(example_retime(), write_retime_sidecar);
  v1["version"] = 1;
  const int whole[5] = {1001, 1001, 1003, 1004, 1005};
  for (size_t i = 0; i < 5; ++i) {
    v1["frames"][i].erase("source_position");
    v1["frames"][i].erase("flow_reaches");
    v1["frames"][i]["source_frame"] = whole[i];
  }
  const RetimeSidecar old = parse_retime_sidecar(v1.dump(1), "old.json");
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(old.frames[i].source_position, whole[i]);
    EXPECT_TRUE(old.frames[i].whole_source());
    EXPECT_FALSE(old.frames[i].flow_reaches.has_value());
  }
  // A fractional source_frame is not version 1.
  v1["frames"][1]["source_frame"] = 1001.5;
  try {
    parse_retime_sidecar(v1.dump(1), "old.json");
    ADD_FAILURE() << "a version 1 sidecar with a fractional source_frame was read";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().field, "frames[1].source_frame");
  }
}

TEST(SidecarTest, EveryMalformedRetimeClassGetsItsOwnMessage) {
  const std::vector<Case> cases = {
      {"wrong version", [](Json& j) { j["version"] = 0; }, {}, "version", "schema version 0"},
      {"missing edit", [](Json& j) { j.erase("edit"); }, {}, "edit", "missing"},
      {"edit not object", [](Json& j) { j["edit"] = 3; }, {}, "edit", "expected an object"},
      {"source outside", [](Json& j) { j["frames"][2]["source_position"] = 1005.25; }, 1003,
       "frames[2].source_position", "1005.25 lies outside source_range 1001-1005"},
      {"reach not a flag", [](Json& j) { j["frames"][1]["flow_reaches"] = 1; }, 1002,
       "frames[1].flow_reaches", "expected"},
      {"target length", [](Json& j) { j["frames"][1]["target_beta"].erase(0); }, 1002,
       "frames[1].target_beta", "has 39 values"},
      {"NaN target", [](Json& j) { j["frames"][4]["target_beta"][0] = nullptr; }, 1005,
       "frames[4].target_beta[0]", "is null"},
      {"repeated frame", [](Json& j) { j["frames"][3]["frame"] = 1003; }, 1003, "frames[3].frame",
       "appears twice"},
      {"NaN cost", [](Json& j) { j["cost"] = nullptr; }, {}, "cost", "is null"},
      {"huge range",
       [](Json& j) { j["source_range"][1] = 1e40; },
       {},
       "source_range[1]",
       "expected an integer"},
      {"range backwards",
       [](Json& j) {
         j["source_range"] = {10, 1};
       },
       {},
       "source_range",
       "first <= last"},
  };
  test::expect_each_refused(as_json(example_retime(), write_retime_sidecar), cases,
                            read_retime_sidecar);
}

// `valid`'s JSON with the string "DEEP" replaced by `levels` nested lists. Built as text:
// a Json value that deep would itself recurse that deep when destroyed.
std::string nested_in(const Json& valid, int levels) {
  std::string text = valid.dump();
  const size_t at = text.find("\"DEEP\"");
  return text.replace(at, 6, std::string(levels, '[') + std::string(levels, ']'));
}

// Deep nesting overflowed the stack of whatever walked the document afterwards (100,000
// levels of fit options crashed retime); every JSON reader now refuses more than 64 levels
// while parsing, naming the file.
TEST(SidecarTest, NestingDeeperThan64LevelsIsRefusedByEveryJsonReader) {
  using Parse = std::function<void(const std::string&, const std::string&)>;
  Json fit = as_json(example_fit(), write_fit_sidecar);
  fit["options"]["deep"] = "DEEP";  // the root and options are two levels
  Json retime = as_json(example_retime(), write_retime_sidecar);
  retime["edit"]["deep"] = "DEEP";
  const Json edit = {{"schema", "mien.edit"},
                     {"version", 1},
                     {"ease_frames", 4},
                     {"edits", {{{"type", "magnitude"}, {"alpha", 0.5}, {"deep", "DEEP"}}}}};
  const Json landmarks = {{"schema", "mien.landmarks"},
                          {"version", 1},
                          {"point_count", 68},
                          {"image_size", {360, 288}},
                          {"source", "test"},
                          {"frames", Json::array()},
                          {"extra", "DEEP"}};
  const std::vector<std::tuple<const char*, Json, int, Parse>> readers = {
      {"fit", fit, 2, [](const std::string& t, const std::string& n) { parse_fit_sidecar(t, n); }},
      {"retime", retime, 2,
       [](const std::string& t, const std::string& n) { parse_retime_sidecar(t, n); }},
      {"edit", edit, 3, [](const std::string& t, const std::string& n) { parse_edit_spec(t, n); }},
      {"landmarks", landmarks, 1,
       [](const std::string& t, const std::string& n) { parse_landmark_track(t, n); }}};
  for (const auto& [what, valid, around, parse] : readers) {
    for (int levels : {64 - around + 1, 100000}) {
      try {
        parse(nested_in(valid, levels), "deep.json");
        ADD_FAILURE() << what << ": " << around + levels << " levels accepted";
      } catch (const Error& error) {
        EXPECT_EQ(error.context().file, "deep.json") << what;
        EXPECT_THAT(error.message(), HasSubstr("deeper than 64 levels")) << what;
      }
    }
  }
  // 64 levels in all are allowed (free-form options may nest).
  EXPECT_NO_THROW(parse_fit_sidecar(nested_in(fit, 62), "deep.json"));
}

}  // namespace
}  // namespace mien
