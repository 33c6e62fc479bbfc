// The stage API shared by the command line and the nodes: fit and retime entry points with
// their provenance, stale-sidecar refusals, option validation, the fit's termination and
// cancel, the edit spec written back, and the overlays.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/model_file.hpp"
#include "mien/review/overlay.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/stage/fit_stage.hpp"
#include "mien/stage/flow_stage.hpp"
#include "mien/stage/retime_stage.hpp"
#include "mien/stage/track_stage.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

// A folder of its own per test, removed afterwards.
struct Folder {
  test::TempDir dir;
  explicit Folder(const std::string&) {}
  const fs::path& path() const { return dir.path(); }
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

// A 40-frame synthetic shot's landmarks, written as a track file.
std::string write_track(const Folder& folder, unsigned seed = 1) {
  test::SyntheticShotOptions options;
  options.frames = 40;
  options.seed = seed;
  const test::SyntheticShot shot = test::make_synthetic_shot(model(), options);
  const std::string path = folder.file("shot.landmarks.json");
  write_landmark_track(path, shot.track);
  return path;
}

TEST(StageTest, FitStageFillsProvenanceAndSummary) {
  const Folder folder("fit");
  const std::string track = write_track(folder);
  const FitStageResult fit = fit_landmarks_file(model(), "the-model-path", track, default_fit_options(FitMethod::joint));
  EXPECT_EQ(fit.sidecar.model.name, model().name().empty() ? "the-model-path" : model().name());
  EXPECT_EQ(fit.sidecar.landmarks.path, track);
  EXPECT_EQ(fit.sidecar.landmarks.checksum, reference_to(track).checksum);
  EXPECT_EQ(fit.summary.observed, 40);
  EXPECT_EQ(fit.summary.interpolated, 0);
  EXPECT_GT(fit.summary.reprojection_rms_px, 0.3);  // the shot has 1 px noise
  EXPECT_LT(fit.summary.reprojection_rms_px, 2.0);
  EXPECT_FALSE(fit.sidecar.termination.empty());
  ASSERT_EQ(fit.sidecar.frames.front().landmark_vertices.size(), 68u);
  // The sidecar round-trips the new fields byte for byte.
  write_fit_sidecar(folder.file("a.fit.json"), fit.sidecar);
  const FitSidecar back = read_fit_sidecar(folder.file("a.fit.json"));
  EXPECT_EQ(back.termination, fit.sidecar.termination);
  EXPECT_EQ(back.frames[7].landmark_vertices, fit.sidecar.frames[7].landmark_vertices);
  write_fit_sidecar(folder.file("b.fit.json"), back);
  EXPECT_EQ(test::file_bytes(folder.file("a.fit.json")), test::file_bytes(folder.file("b.fit.json")));
}

TEST(StageTest, AStaleFitIsRefusedAndAMissingInputIsNotChecked) {
  const Folder folder("stale");
  const std::string track = write_track(folder);
  const FitStageResult fit = fit_landmarks_file(model(), "m", track, default_fit_options(FitMethod::joint));
  const std::string fit_path = folder.file("shot.fit.json");
  write_fit_sidecar(fit_path, fit.sidecar);
  EXPECT_NO_THROW(require_usable_fit(fit.sidecar, fit_path, model()));

  write_track(folder, 2);  // re-tracked: other landmarks in the same file
  const Error stale = [&] {
    try {
      require_usable_fit(fit.sidecar, fit_path, model());
    } catch (const Error& error) {
      return error;
    }
    ADD_FAILURE() << "a stale fit was accepted";
    return Error({}, "accepted");
  }();
  EXPECT_EQ(stale.context().file, fit_path);
  EXPECT_NE(stale.message().find("stale"), std::string::npos) << stale.message();
  EXPECT_NE(stale.message().find(track), std::string::npos) << stale.message();
  // The retime stage refuses the stale fit before retiming.
  EditSpec spec;
  spec.edits.resize(1);
  spec.edits[0].alpha = 0.5;
  EXPECT_THROW(retime_fit_file(model(), fit_path, spec), Error);

  fs::remove(fs::path(track));  // moved away: cannot be checked, so not refused
  EXPECT_NO_THROW(require_usable_fit(fit.sidecar, fit_path, model()));
}

// An identity edit toward another shot's fit: the retime stage reads that fit (the edit's
// mathematics reads no file) and moves γ halfway to its γ; apply_edits alone refuses the
// edit until load_identity_fits has read it, and a missing fit is named.
TEST(StageTest, AnIdentityEditReadsTheOtherFitInTheStageNotInTheMathematics) {
  const Folder folder("identity");
  const std::string fit_path = folder.file("shot.fit.json"),
                    other_path = folder.file("other.fit.json");
  const FitOptions options = default_fit_options(FitMethod::joint);
  write_fit_sidecar(fit_path,
                    fit_landmarks_file(model(), "m", write_track(folder, 1), options).sidecar);
  const std::string other_track = folder.file("other.landmarks.json");
  fs::rename(write_track(folder, 2), other_track);
  write_fit_sidecar(other_path, fit_landmarks_file(model(), "m", other_track, options).sidecar);
  const FitSidecar fit = read_fit_sidecar(fit_path), other = read_fit_sidecar(other_path);
  ASSERT_GT((fit.gamma - other.gamma).norm(), 1e-3) << "the two shots need different identities";

  EditSpec spec;
  spec.edits.resize(1);
  spec.edits[0].kind = ExpressionEdit::Kind::identity;
  spec.edits[0].alpha = 0.5;
  spec.edits[0].identity_fit = other_path;
  try {
    apply_edits(spec, fit, model());
    ADD_FAILURE() << "an identity fit that was not read was used";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, other_path);
  }
  const RetimeStageResult retime = retime_fit_file(model(), fit_path, spec);
  const Eigen::VectorXd expected = fit.gamma + 0.5 * (other.gamma - fit.gamma);
  EXPECT_LT((retime.edited.target_gamma - expected).norm(), 1e-12 * (1 + expected.norm()));
  EXPECT_EQ(retime.sidecar.edit["edits"], to_json(spec)["edits"])
      << "the sidecar records the edit as given";

  spec.edits[0].identity_fit = folder.file("missing.fit.json");
  try {
    retime_fit_file(model(), fit_path, spec);
    ADD_FAILURE() << "a missing identity fit was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.fit.json"), std::string::npos)
        << error.what();
  }
}

TEST(StageTest, ARelativeInputIsFoundBesideTheSidecar) {
  const Folder folder("relative");
  write_track(folder);
  const FileReference reference{"shot.landmarks.json", reference_to(folder.file("shot.landmarks.json")).checksum};
  const std::optional<std::string> found = locate_reference(reference, folder.file("shot.fit.json"));
  ASSERT_TRUE(found);
  EXPECT_EQ(fs::path(*found), folder.path() / "shot.landmarks.json");
  EXPECT_FALSE(locate_reference({"nowhere.json", 0}, folder.file("shot.fit.json")));
}

// The stages take values as they take files: a track or a fit already read, with the file
// it was read from, gives the sidecar the file gives, byte for byte.
TEST(StageTest, TheFitAndRetimeStagesTakeValuesAsTheyTakeFiles) {
  const Folder folder("values");
  const std::string track = write_track(folder);
  const FitOptions options = default_fit_options(FitMethod::joint);
  write_fit_sidecar(folder.file("file.fit.json"),
                    fit_landmarks_file(model(), "m", track, options).sidecar);
  write_fit_sidecar(
      folder.file("value.fit.json"),
      fit_landmark_track(model(), "m", read_landmark_track(track), reference_to(track), options)
          .sidecar);
  EXPECT_EQ(test::file_bytes(folder.file("file.fit.json")),
            test::file_bytes(folder.file("value.fit.json")));

  const std::string fit_path = folder.file("file.fit.json");
  EditSpec spec;
  spec.edits.resize(1);
  spec.edits[0].alpha = 0.5;
  write_retime_sidecar(folder.file("file.retime.json"),
                       retime_fit_file(model(), fit_path, spec).sidecar);
  write_retime_sidecar(
      folder.file("value.retime.json"),
      retime_fit(model(), read_fit_sidecar(fit_path), reference_to(fit_path), spec).sidecar);
  EXPECT_EQ(test::file_bytes(folder.file("file.retime.json")),
            test::file_bytes(folder.file("value.retime.json")));
}

TEST(StageTest, RetimeStageRecordsTheFitAndRefusesAChangedFit) {
  const Folder folder("retime");
  const std::string track = write_track(folder);
  const std::string fit_path = folder.file("shot.fit.json");
  write_fit_sidecar(fit_path, fit_landmarks_file(model(), "m", track, default_fit_options(FitMethod::joint)).sidecar);
  EditSpec spec;
  spec.edits.resize(1);
  spec.edits[0].alpha = 0.5;
  const RetimeStageResult retime = retime_fit_file(model(), fit_path, spec);
  EXPECT_EQ(retime.sidecar.fit.path, fit_path);
  EXPECT_EQ(retime.sidecar.fit.checksum, reference_to(fit_path).checksum);
  EXPECT_EQ(retime.sidecar.frames.size(), 40u);
  EXPECT_EQ(retime.summary.moved, summarize_retime(retime.sidecar).moved);
  const std::string retime_path = folder.file("shot.retime.json");
  write_retime_sidecar(retime_path, retime.sidecar);
  const FitSidecar fit = read_fit_sidecar(fit_path);
  EXPECT_NO_THROW(require_usable_retime(retime.sidecar, retime_path, fit, fit_path, model()));
  EXPECT_NO_THROW(require_fresh_retime(retime.sidecar, retime_path));

  FitOptions other = default_fit_options(FitMethod::joint);
  other.lambda_velocity = 10;
  write_fit_sidecar(fit_path, fit_landmarks_file(model(), "m", track, other).sidecar);
  EXPECT_THROW(require_fresh_retime(retime.sidecar, retime_path), Error);
  EXPECT_THROW(require_usable_retime(retime.sidecar, retime_path, read_fit_sidecar(fit_path), fit_path, model()), Error);
}

// The flow stage draws what the pieces it stands for draw (the edit's frames, the topology, the
// mesh, the rasteriser), bit for bit, at the frame's size and at a render scale; a frame the
// retime does not hold is all zeros; a changed fit is refused when the stage is built.
TEST(StageTest, TheFlowStageDrawsTheEditsFlowAndRefusesAChangedFit) {
  const Folder folder("flow");
  const std::string track = write_track(folder);
  const std::string fit_path = folder.file("shot.fit.json"),
                    retime_path = folder.file("shot.retime.json");
  write_fit_sidecar(
      fit_path,
      fit_landmarks_file(model(), "m", track, default_fit_options(FitMethod::joint)).sidecar);
  EditSpec spec;
  spec.edits.resize(1);
  spec.edits[0].alpha = 1.8;
  write_retime_sidecar(retime_path, retime_fit_file(model(), fit_path, spec).sidecar);
  const auto shared = std::make_shared<const FaceModel>(model());
  const auto fit = std::make_shared<const FitSidecar>(read_fit_sidecar(fit_path));
  const auto retime = std::make_shared<const RetimeSidecar>(read_retime_sidecar(retime_path));
  const ExpressionFlowStage stage(shared, fit, fit_path, retime, retime_path);
  EXPECT_TRUE(stage.made_from(shared, fit, retime));
  const int t = fit->first_frame + 20;
  const ExpressionFlowOptions options;
  const auto rgba = [](int width, int height, float fill) {
    Image image;
    image.data_window = image.display_window = {0, 0, width, height};
    image.channels = {"R", "G", "B", "A"};
    image.pixels.assign(image.value_count(), fill);  // anything the renderer must overwrite
    return image;
  };
  const FlowTopology topology(model());
  const EditFrames frames(model(), *fit, *retime, retime_path);
  for (const double scale : {1.0, 0.5}) {
    const int width = static_cast<int>(fit->image_width * scale),
              height = static_cast<int>(fit->image_height * scale);
    Image drawn = rgba(width, height, -7), expected = rgba(width, height, -7);
    stage.render(t, options, view_of(drawn), drawn.data_window, scale, scale);
    render_expression_flow(
        topology,
        scaled_flow_mesh(build_flow_mesh(topology, frames.faces(t), options), scale, scale),
        view_of(expected), expected.data_window);
    EXPECT_EQ(drawn.pixels, expected.pixels) << "scale " << scale;
    double matte = 0;
    for (size_t i = 3; i < drawn.pixels.size(); i += 4) matte += drawn.pixels[i];
    EXPECT_GT(matte, 100 * scale * scale) << "the face covers the frame's middle";
  }
  EXPECT_EQ(stage.meshes_computed(), 2) << "one mesh per scale";
  // A host's tiles (odd sizes, so they straddle the face's edges): the pixels of the whole,
  // from the mesh the whole frame's render made.
  Image whole = rgba(fit->image_width, fit->image_height, -7);
  stage.render(t, options, view_of(whole), whole.data_window);
  Image tiled = rgba(fit->image_width, fit->image_height, -7);
  for (int y = 0; y < fit->image_height; y += 5)
    for (int x = 0; x < fit->image_width; x += 7)
      stage.render(t, options, view_of(tiled), intersect(Rect{x, y, 7, 5}, tiled.data_window));
  EXPECT_EQ(tiled.pixels, whole.pixels);
  EXPECT_EQ(stage.meshes_computed(), 2) << "the tiles drew the kept mesh";
  Image banded = rgba(fit->image_width, fit->image_height, -7);  // rows on 3 threads at once
  stage.render(t, options, view_of(banded), banded.data_window, 1, 1, FlowStart::retimed_source,
               test::threaded_row_bands(3));
  EXPECT_EQ(banded.pixels, whole.pixels);
  ExpressionFlowOptions unlimited;
  unlimited.max_residual_cm = 0;
  stage.render(t, unlimited, view_of(tiled), tiled.data_window);
  EXPECT_EQ(stage.meshes_computed(), 3) << "other options, another mesh";
  Image outside = rgba(8, 8, 7);
  stage.render(fit->last_frame + 5, options, view_of(outside), outside.data_window);
  EXPECT_TRUE(
      std::all_of(outside.pixels.begin(), outside.pixels.end(), [](float v) { return v == 0; }));

  FitOptions other = default_fit_options(FitMethod::joint);
  other.lambda_velocity = 10;
  write_fit_sidecar(fit_path, fit_landmarks_file(model(), "m", track, other).sidecar);
  EXPECT_THROW(
      ExpressionFlowStage(shared, std::make_shared<const FitSidecar>(read_fit_sidecar(fit_path)),
                          fit_path, retime, retime_path),
      Error);
}

// A grey frame of this size: no face in it.
Image grey_frame(int width, int height) {
  Image image;
  image.display_window = image.data_window = {0, 0, width, height};
  image.channels = {"R", "G", "B"};
  image.pixels.assign(image.value_count(), 0.4f);
  return image;
}

TEST(StageTest, TheTrackStageKeepsToOneShotAndRefusesATrackWithoutAFace) {
  TrackStage stage({}, "test");
  stage.add(grey_frame(96, 64), 7, "a.0007.exr");
  stage.add(grey_frame(96, 64), 8, "a.0008.exr");
  try {  // another size: another shot
    stage.add(grey_frame(64, 96), 9, "a.0009.exr");
    ADD_FAILURE() << "a frame of another size was tracked";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "a.0009.exr");
    EXPECT_EQ(error.context().frame, 9);
  }
  Image stretched = grey_frame(96, 64);
  stretched.pixel_aspect = 2;
  EXPECT_THROW(stage.add(stretched, 9, "a.0009.exr"), Error);
  const LandmarkTrack track = std::move(stage).take();
  ASSERT_EQ(track.frames.size(), 2u);
  EXPECT_EQ(track.image_width, 96);
  EXPECT_EQ(track.source, "test");

  const TrackSummary summary = summarize_track(track);
  EXPECT_EQ(summary.detected + summary.tracked, 0);
  EXPECT_EQ(summary.lost, (std::vector<int>{7, 8}));
  EXPECT_EQ(summary.median_face_width_px, 0);
  try {
    require_a_face(track, {"a.####.exr", {}, {}}, "no track written");
    ADD_FAILURE() << "a track without a face passed";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "a.####.exr");
    EXPECT_NE(error.message().find("no face found in any of the 2 frames (7-8); no track written"),
              std::string::npos)
        << error.message();
  }
  require_a_face(LandmarkTrack{}, {}, "");  // nothing tracked: nothing to refuse
}

TEST(StageTest, OptionsOutOfRangeAreRefusedNamingTheOption) {
  const auto field_of = [](const auto& options) {
    try {
      options.validate();
    } catch (const Error& error) {
      return error.context().field;
    }
    return std::string("accepted");
  };
  FitOptions fit;
  EXPECT_EQ(field_of(fit), "accepted");
  fit.landmark_sigma_px = std::nan("");
  EXPECT_EQ(field_of(fit), "landmark_sigma_px");
  fit = FitOptions{};
  fit.lambda_identity = INFINITY;
  EXPECT_EQ(field_of(fit), "lambda_identity");
  fit = FitOptions{};
  fit.huber_sigmas = -1;
  EXPECT_EQ(field_of(fit), "huber_sigmas");
  fit = FitOptions{};
  fit.max_iterations = 0;
  EXPECT_EQ(field_of(fit), "max_iterations");
  RetimeOptions retime;
  EXPECT_EQ(field_of(retime), "accepted");
  retime.max_step_frames = 0;
  EXPECT_EQ(field_of(retime), "max_step");
  retime = RetimeOptions{};
  retime.component_weight = std::nan("");
  EXPECT_EQ(field_of(retime), "component_weight");
  EXPECT_EQ(parse_contour_rule("visible", "--contours"), ContourRule::visible);
  EXPECT_THROW(parse_contour_rule("silhouette", "--contours"), Error);
}

TEST(StageTest, TheFitSaysWhenItStoppedAtItsCapAndCanBeCancelled) {
  test::SyntheticShotOptions shot_options;
  shot_options.frames = 30;
  const test::SyntheticShot shot = test::make_synthetic_shot(model(), shot_options);
  FitOptions options = default_fit_options(FitMethod::joint);
  options.max_iterations = 2;
  const FitResult capped = fit_shot(model(), shot.track, options);
  EXPECT_EQ(capped.termination, FitTermination::iteration_cap);
  EXPECT_GT(capped.last_relative_decrease, options.relative_tolerance);
  EXPECT_NE(capped.stop_reason.find("last relative decrease"), std::string::npos);

  options.max_iterations = 20;
  int calls = 0;
  const FitResult cancelled = fit_shot(model(), shot.track, options, [&](const ProgressStep& step) {
    ++calls;
    EXPECT_EQ(step.done, calls);
    EXPECT_EQ(step.total, 20);
    EXPECT_GT(step.energy.value_or(0), 0);
    return step.done < 2;
  });
  EXPECT_EQ(cancelled.termination, FitTermination::cancelled);
  EXPECT_EQ(cancelled.iterations, 2);
  // Energies after the cancel are those of an honest descent: never up.
  for (size_t i = 1; i < cancelled.energies.size(); ++i)
    EXPECT_LE(cancelled.energies[i].total, cancelled.energies[i - 1].total * (1 + 1e-12));

  // The per-frame baseline sums its frames' energies instead of printing E 0 -> 0.
  const FitResult per_frame = fit_shot(model(), shot.track, default_fit_options(FitMethod::per_frame));
  ASSERT_EQ(per_frame.energies.size(), 2u);
  EXPECT_GT(per_frame.energies.front().total, per_frame.energies.back().total);
  EXPECT_GT(per_frame.energies.back().total, 0);
  EXPECT_EQ(per_frame.termination, FitTermination::per_frame);
}

TEST(StageTest, AnEditSpecWrittenBackParsesToTheSameSpec) {
  EditSpec spec;
  spec.ease_frames = 7;
  ExpressionEdit smile;
  smile.alpha = 1.6;
  smile.first_frame = 10;
  smile.last_frame = 30;
  smile.components = {"mouthSmile_L", "mouthSmile_R"};
  ExpressionEdit neutral_model;
  neutral_model.alpha = 0.5;
  neutral_model.model_neutral = true;
  ExpressionEdit from_frame;
  from_frame.alpha = 0.25;
  from_frame.neutral_frame = 12;
  ExpressionEdit replace;
  replace.kind = ExpressionEdit::Kind::replace;
  replace.first_frame = 20;
  replace.last_frame = 25;
  replace.key_frame = 22;
  ExpressionEdit identity;
  identity.kind = ExpressionEdit::Kind::identity;
  identity.alpha = 0.5;
  identity.training_identity = 3;
  spec.edits = {smile, neutral_model, from_frame, replace, identity};
  const std::string text = to_json(spec).dump();
  const EditSpec back = parse_edit_spec(text, "written");
  ASSERT_EQ(back.edits.size(), spec.edits.size());
  EXPECT_EQ(back.ease_frames, 7);
  for (size_t i = 0; i < spec.edits.size(); ++i) {
    const ExpressionEdit &a = spec.edits[i], &b = back.edits[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.alpha, b.alpha) << i;
    EXPECT_EQ(a.first_frame, b.first_frame) << i;
    EXPECT_EQ(a.last_frame, b.last_frame) << i;
    EXPECT_EQ(a.neutral_frame, b.neutral_frame) << i;
    EXPECT_EQ(a.model_neutral, b.model_neutral) << i;
    EXPECT_EQ(a.components, b.components) << i;
    EXPECT_EQ(a.key_frame, b.key_frame) << i;
    EXPECT_EQ(a.training_identity, b.training_identity) << i;
  }
  EXPECT_EQ(to_json(back).dump(), text);
}

TEST(StageTest, TheIbugLayoutMapsSixtySixAndSixtyEightPointsBothWays) {
  for (int i = 0; i < ibug68::kPaperPointCount; ++i)
    EXPECT_EQ(ibug68::track_index(ibug68::point_of(i, 66), 66), i);
  EXPECT_EQ(ibug68::track_index(60, 66), -1);
  EXPECT_EQ(ibug68::track_index(64, 66), -1);
  for (int k = 0; k < 68; ++k) EXPECT_EQ(ibug68::point_of(ibug68::track_index(k, 68), 68), k);
}

// The fit overlay puts each landmark's fitted vertex where the pose projects it, and draws
// nothing far from the face; values stay premultiplied (alpha ≥ colour).
TEST(StageTest, FitOverlayMarksTheProjectedLandmarkVertices) {
  test::SyntheticShotOptions shot_options;
  shot_options.frames = 10;
  const test::SyntheticShot shot = test::make_synthetic_shot(model(), shot_options);
  const FitResult result = fit_shot(model(), shot.track, default_fit_options(FitMethod::joint));
  const FitSidecar fit = to_sidecar(result, model(), shot.track, default_fit_options(FitMethod::joint));
  Image canvas;
  canvas.display_window = canvas.data_window = {0, 0, shot.track.image_width, shot.track.image_height};
  canvas.channels = {"R", "G", "B", "A"};
  canvas.pixels.assign(canvas.value_count(), 0.0f);
  const ImageView view = view_of(canvas);
  const FitFrame& frame = fit.frames[4];
  draw_fit_overlay(view, view.bounds, model(), fit, frame, nullptr, 68);  // mesh and fitted vertices
  const Eigen::Matrix2Xd projected = project(frame.pose, model().shape(frame.beta, fit.gamma));
  int blue = 0, orange = 0;
  for (int k = 0; k < 68; ++k) {
    const Eigen::Vector2d p = projected.col(frame.landmark_vertices[static_cast<size_t>(k)]);
    const float* pixel = view.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
    blue += pixel[2] > 0.5f && pixel[2] > 2 * pixel[0];
    orange += pixel[0] > 0.5f && pixel[0] > 2 * pixel[2];
    EXPECT_GT(pixel[3], 0.5f) << k;
  }
  EXPECT_GE(blue, 40);    // the 51 interior landmarks (some under a residual line)
  EXPECT_GE(orange, 12);  // the 17 contour landmarks
  for (size_t i = 0; i < canvas.pixels.size(); i += 4)
    for (int c = 0; c < 3; ++c) ASSERT_LE(canvas.pixels[i + c], canvas.pixels[i + 3] + 1e-6f);
  EXPECT_EQ(view.pixel(0, 0)[3], 0.0f);  // a corner, far from the face

  // With the tracked points: each ends in a red dot over the markers.
  draw_fit_overlay(view, view.bounds, model(), fit, frame, shot.track.find(frame.frame), 68);
  int red = 0;
  const Eigen::Matrix2Xd& tracked = shot.track.find(frame.frame)->points;
  for (Eigen::Index k = 0; k < tracked.cols(); ++k) {
    const float* pixel = view.pixel(static_cast<int>(tracked(0, k)), static_cast<int>(tracked(1, k)));
    red += pixel[0] > 0.5f && pixel[0] > 3 * pixel[2] && pixel[1] < 0.3f;
  }
  EXPECT_GE(red, 60);
}

}  // namespace
}  // namespace mien
