// Boundary Blend: what it must leave alone (beyond the correction's reach, extra channels, the
// premultiplication), tiling, the seam it leaves, the edit plan's short circuit, and the
// blend stage the command line and the node run (its kept plans and its channel rule).
#include "mien/pixels/boundary_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "face_render.hpp"
#include "mien/model/model_file.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/stage/blend_stage.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

class BoundaryBlendTest : public test::FaceModelFixture {
 protected:
  // The flow image of frame t moving `faces`.
  static Image flow_of(const FlowFaces& faces, const test::FaceScene& scene) {
    Image flow;
    flow.data_window = flow.display_window = {0, 0, scene.width, scene.height};
    flow.channels = {"R", "G", "B", "A"};
    flow.pixels.assign(flow.value_count(), 0.0f);
    render_expression_flow(*topology_, build_flow_mesh(*topology_, faces), view_of(flow), flow.data_window);
    return flow;
  }
};

TEST_F(BoundaryBlendTest, BeyondTheCorrectionsReachTheOutputIsFrameTBitForBit) {
  test::FaceScene scene;
  scene.width = 640;  // room around the head
  scene.height = 512;
  const FlowFaces faces{shape(0.1), test::centred_pose(scene, 4), shape(0.9, 0.2), test::centred_pose(scene)};
  Image target = test::render_textured_face(*model_, *topology_, shape(0.1), test::centred_pose(scene), scene);
  target.at(3, 3, 0) = NAN;  // a non-finite value far from the face must pass through as it is
  target.at(5, 3, 1) = INFINITY;
  const Image source = test::render_textured_face(*model_, *topology_, faces.source_shape, faces.source_pose, scene);
  const Image flow = flow_of(faces, scene);
  BlendFrame frame{view_of(target), view_of(source), false, view_of(flow)};
  const BlendPlan plan = plan_boundary_blend(frame);
  Image out = target;
  std::fill(out.pixels.begin(), out.pixels.end(), 0.0f);
  render_boundary_blend(frame, plan, {}, view_of(out), out.data_window);
  int untouched = 0, edited = 0;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const bool same = std::memcmp(&out.at(x, y, 0), &target.at(x, y, 0), 4 * sizeof(float)) == 0;
      if (plan.leaves_alone(x, y)) {
        ASSERT_TRUE(same) << x << "," << y;
        ++untouched;
      } else {
        edited += !same;
      }
    }
  EXPECT_GT(untouched, 20000);
  EXPECT_GT(edited, 10000);
}

TEST_F(BoundaryBlendTest, ExtraChannelsArePassedThroughAndPremultipliedAlphaStaysSo) {
  const test::FaceScene scene;
  const FlowFaces faces{shape(0.1), test::centred_pose(scene), shape(1.0, 0.3), test::centred_pose(scene)};
  // RGBA premultiplied by an alpha that varies, plus Z.
  const Image rgba = test::render_textured_face(*model_, *topology_, faces.source_shape, faces.source_pose, scene);
  Image target;
  target.data_window = target.display_window = rgba.data_window;
  target.channels = {"R", "G", "B", "A", "Z"};
  target.pixels.resize(target.value_count());
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const float alpha = 0.3f + 0.7f * static_cast<float>(x) / scene.width;
      for (int c = 0; c < 3; ++c) target.at(x, y, c) = alpha * rgba.at(x, y, c);
      target.at(x, y, 3) = alpha;
      target.at(x, y, 4) = 100.0f + x + 1000.0f * y;
    }
  const Image flow = flow_of(faces, scene);
  BlendFrame frame{view_of(target), view_of(target), true, view_of(flow)};
  Image out = target;
  boundary_blend(frame, {}, view_of(out), out.data_window);
  int moved = 0;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      ASSERT_EQ(out.at(x, y, 4), target.at(x, y, 4)) << "Z at " << x << "," << y;
      const float alpha = out.at(x, y, 3);
      for (int c = 0; c < 3; ++c) ASSERT_LE(out.at(x, y, c), alpha + 1e-6f) << "not premultiplied at " << x << "," << y;
      moved += out.at(x, y, 0) != target.at(x, y, 0);
    }
  EXPECT_GT(moved, 5000);
}

TEST_F(BoundaryBlendTest, TilesGiveThePixelsOfTheWholeFrame) {
  const test::FaceScene scene;
  const FlowFaces faces{shape(0.2), test::centred_pose(scene, 6), shape(0.8, 0.2), test::centred_pose(scene)};
  test::FaceScene shifted = scene;
  shifted.background_shift = 3;
  const Image target = test::render_textured_face(*model_, *topology_, shape(0.2), test::centred_pose(scene), scene);
  const Image source = test::render_textured_face(*model_, *topology_, faces.source_shape, faces.source_pose, shifted);
  const Image flow = flow_of(faces, scene);
  const BlendFrame frame{view_of(target), view_of(source), false, view_of(flow)};
  Image whole = target, tiled = target;
  boundary_blend(frame, {}, view_of(whole), whole.data_window);
  for (int ty = 0; ty < scene.height; ty += 100)
    for (int tx = 0; tx < scene.width; tx += 70)
      boundary_blend(frame, {}, view_of(tiled), intersect({tx, ty, 70, 100}, tiled.data_window));
  EXPECT_EQ(std::memcmp(whole.pixels.data(), tiled.pixels.data(), whole.pixels.size() * sizeof(float)), 0);
}

TEST_F(BoundaryBlendTest, TheStagePlansAFrameOnceForItsTilesAndGivesTheFunctionsPixels) {
  const test::FaceScene scene;
  const FlowFaces faces{shape(0.2), test::centred_pose(scene, 6), shape(0.8, 0.2),
                        test::centred_pose(scene)};
  test::FaceScene shifted = scene;
  shifted.background_shift = 3;
  const Image target =
      test::render_textured_face(*model_, *topology_, shape(0.2), test::centred_pose(scene), scene);
  const Image source = test::render_textured_face(*model_, *topology_, faces.source_shape,
                                                  faces.source_pose, shifted);
  const Image flow = flow_of(faces, scene);
  Image expected = target;
  boundary_blend({view_of(target), view_of(source), false, view_of(flow)}, {}, view_of(expected),
                 expected.data_window);

  BoundaryBlendStage stage(2);
  const BoundaryBlendOptions defaults;
  BlendStageFrame frame;
  frame.target = view_of(target);
  frame.source = view_of(source);
  frame.face_flow = view_of(flow);
  Image tiled = target;
  for (int ty = 0; ty < scene.height; ty += 100)
    for (int tx = 0; tx < scene.width; tx += 70)
      stage.render(frame, defaults, view_of(tiled), intersect({tx, ty, 70, 100}, tiled.data_window),
                   {"frame 7", nullptr});
  EXPECT_EQ(std::memcmp(expected.pixels.data(), tiled.pixels.data(),
                        expected.pixels.size() * sizeof(float)),
            0);
  EXPECT_EQ(stage.plans_computed(), 1);  // one plan for every tile of the frame
  Image banded = target;  // the rows on three threads at once, as a host's multithread suite
  stage.render(frame, defaults, view_of(banded), banded.data_window, {"frame 7", nullptr},
               test::threaded_row_bands(3));
  EXPECT_EQ(std::memcmp(expected.pixels.data(), banded.pixels.data(),
                        expected.pixels.size() * sizeof(float)),
            0);
  EXPECT_EQ(stage.plans_computed(), 1) << "the bands share the frame's plan";
  stage.plan(frame, defaults, {"frame 8", nullptr});
  frame.same_frame = true;  // the same key, but s(t) = t: another plan (no background flow)
  stage.plan(frame, defaults, {"frame 7", nullptr});
  EXPECT_EQ(stage.plans_computed(), 3);
  stage.plan(frame, defaults, {});  // inputs that cannot be named: planned, never kept
  stage.plan(frame, defaults, {});
  EXPECT_EQ(stage.plans_computed(), 3);

  // The channels warped: R, G, B and A when A follows, else R, G, B; anything else is refused.
  EXPECT_EQ(blend_warped_channels({"R", "G", "B", "A", "Z"}, "f.exr", 3), 4);
  EXPECT_EQ(blend_warped_channels({"R", "G", "B", "Z"}, "f.exr", 3), 3);
  EXPECT_THROW(blend_warped_channels({"Y", "A"}, "f.exr", 3), Error);
  BoundaryBlendOptions bad;
  bad.feather = -1;
  EXPECT_THROW(stage.plan(frame, bad, {"frame 9", nullptr}), Error);
  BoundaryBlendOptions reach = defaults;  // the same key, other options: another plan
  reach.correction_reach = 0.5;
  stage.plan(frame, reach, {"frame 7", nullptr});
  EXPECT_EQ(stage.plans_computed(), 4);
}

TEST_F(BoundaryBlendTest, TheSeamIsNoStrongerThanTheOriginalFramesEdges) {
  // Frame t shows smile 0.3; the face is copied from a frame j with smile 0.9, turned by 4°
  // and shifted 3 px with its background, so that the background flow and the correction
  // both have work. The gradient energy along the seam must stay within 1.1 x the original's.
  const test::FaceScene scene;
  test::FaceScene shifted = scene;
  shifted.background_shift = 3;
  for (const double yaw : {0.0, 10.0}) {
    const Pose pose = test::centred_pose(scene, yaw);
    Pose source_pose = test::centred_pose(scene, yaw + 4);
    source_pose.translation.x() += 3;
    const FlowFaces faces{shape(0.9, 0.2), source_pose, shape(0.6, 0.1), pose};
    const Image target = test::render_textured_face(*model_, *topology_, shape(0.3), pose, scene);
    const Image source = test::render_textured_face(*model_, *topology_, faces.source_shape, source_pose, shifted);
    const Image flow = flow_of(faces, scene);
    const BlendFrame frame{view_of(target), view_of(source), false, view_of(flow)};
    const BlendPlan plan = plan_boundary_blend(frame);
    Image out = target;
    render_boundary_blend(frame, plan, {}, view_of(out), out.data_window);
    const double ratio = seam_gradient_ratio(frame, plan, view_of(out));
    std::printf("yaw %.0f: seam gradient energy %.3f x the original's\n", yaw, ratio);
    EXPECT_LE(ratio, 1.1);
    EXPECT_GT(ratio, 0.5);  // and not blurred away
  }
}

TEST_F(BoundaryBlendTest, AFrameWithoutAFaceIsFrameT) {
  const test::FaceScene scene;
  Image target = test::render_textured_face(*model_, *topology_, shape(0), test::centred_pose(scene), scene);
  Image flow;
  flow.data_window = flow.display_window = target.data_window;
  flow.channels = {"R", "G", "B", "A"};
  flow.pixels.assign(flow.value_count(), 0.0f);
  Image out = target;
  std::fill(out.pixels.begin(), out.pixels.end(), 0.5f);
  boundary_blend({view_of(target), view_of(target), true, view_of(flow)}, {}, view_of(out), out.data_window);
  EXPECT_EQ(out.pixels, target.pixels);
}

// A two-frame fit and retime of a made-up shot, for the edit plan.
struct TwoFrameEdit {
  FitSidecar fit;
  RetimeSidecar retime;
};
TwoFrameEdit two_frame_edit(const FaceModel& model) {
  TwoFrameEdit edit;
  edit.fit.model.checksum = model.checksum();
  edit.fit.model.expression_modes = model.expression_modes();
  edit.fit.model.identity_modes = model.identity_modes();
  edit.fit.first_frame = 10;
  edit.fit.last_frame = 11;
  edit.fit.image_width = edit.fit.image_height = 384;
  edit.fit.gamma = model.mean_identity();
  for (int f = 10; f <= 11; ++f) {
    FitFrame frame;
    frame.frame = f;
    frame.beta = model.mix_expressions({{"mouthSmile_L", 0.1 * f}});
    frame.pose.scale = 13;
    edit.fit.frames.push_back(frame);
  }
  edit.retime.model.checksum = model.checksum();
  edit.retime.model.expression_modes = model.expression_modes();
  edit.retime.model.identity_modes = model.identity_modes();
  edit.retime.target_gamma = edit.fit.gamma;
  edit.retime.source_first = 10;
  edit.retime.source_last = 11;
  for (const FitFrame& frame : edit.fit.frames) edit.retime.frames.push_back({frame.frame, double(frame.frame), frame.beta, {}});
  return edit;
}

TEST_F(BoundaryBlendTest, AnIdentityEditLeavesEveryFrameAloneWithoutComputingAFlow) {
  TwoFrameEdit edit = two_frame_edit(*model_);
  {
    const EditFrames frames(*model_, edit.fit, edit.retime, "r.json");
    EXPECT_TRUE(frames.leaves_alone(10));
    EXPECT_TRUE(frames.leaves_alone(11));
  }
  edit.retime.frames[1].source_position = 10;  // retimed: no longer left alone
  edit.retime.frames[0].target_beta(3) += 1e-9;  // the tiniest edit counts
  const EditFrames frames(*model_, edit.fit, edit.retime, "r.json");
  EXPECT_FALSE(frames.leaves_alone(10));
  EXPECT_FALSE(frames.leaves_alone(11));
  EXPECT_EQ(frames.source_position(11), 10);
}

TEST_F(BoundaryBlendTest, AnEditFromAnotherModelOrOutsideTheFitIsRefused) {
  TwoFrameEdit edit = two_frame_edit(*model_);
  edit.retime.frames[1].source_position = 11.25;  // would need frame 12
  try {
    EditFrames frames(*model_, edit.fit, edit.retime, "r.json");
    ADD_FAILURE() << "accepted a source frame outside the fit";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "r.json");
    EXPECT_EQ(error.context().frame, 11);
  }
  edit = two_frame_edit(*model_);
  edit.retime.model.checksum ^= 1;
  EXPECT_THROW(EditFrames(*model_, edit.fit, edit.retime, "r.json"), Error);
}

TEST_F(BoundaryBlendTest, AFaceFromAnotherFrameIsAlignedWithTheImageDespiteItsPoseError) {
  // Frame j shows the face turned 4 degrees; its fitted pose is off by (1.5, -1) px and 1 % in
  // scale, as a real fit's is. Copied into frame t through that pose, the face lands beside
  // where it belongs; aligned with the image (the background flow over the face), it lands on
  // frame t's own face, which is the truth here (the same expression, only the pose differs).
  test::FaceScene scene;
  const Pose target_pose = test::centred_pose(scene), source_pose = test::centred_pose(scene, 4);
  Pose fitted = source_pose;
  fitted.translation += Eigen::Vector2d(1.5, -1.0);
  fitted.scale *= 1.01;
  const Image target = test::render_textured_face(*model_, *topology_, shape(0.3), target_pose, scene);
  const Image source = test::render_textured_face(*model_, *topology_, shape(0.3), source_pose, scene);
  const Image flow = flow_of({shape(0.3), fitted, shape(0.3), target_pose}, scene);
  const std::vector<bool> inside =
      test::erode(test::face_coverage(*topology_, shape(0.3), target_pose, scene, true), scene.width, scene.height, 4);
  double psnr[2];
  for (const bool align : {false, true}) {
    BoundaryBlendOptions options;
    options.align_face_to_image = align;
    const BlendFrame frame{view_of(target), view_of(source), false, view_of(flow)};
    const BlendPlan plan = plan_boundary_blend(frame, options);
    if (!align) {
      EXPECT_TRUE(plan.face_alignment.isIdentity(0)) << "no alignment asked for";
    }
    Image out = target;
    render_boundary_blend(frame, plan, options, view_of(out), out.data_window);
    psnr[align] = test::psnr(out, target, inside);
  }
  std::printf("PSNR inside the face against frame t's own: through the fitted pose %.1f dB, aligned %.1f dB\n",
              psnr[0], psnr[1]);
  EXPECT_GT(psnr[1], psnr[0] + 5);
  EXPECT_GT(psnr[1], 30);
}

}  // namespace
}  // namespace mien
