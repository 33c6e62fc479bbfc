// Frame interpolation for the smooth retime's fractional source positions: a rendered face
// moving linearly, interpolated half way, against the face rendered at the midpoint pose.
#include "mien/pixels/frame_interpolation.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "face_render.hpp"
#include "mien/base/error.hpp"
#include "mien/model/pose.hpp"

namespace mien {
namespace {

class FrameInterpolationTest : public test::FaceModelFixture {};

// A face moving 4 px right and 2 px down per frame while it turns 2 degrees, over a
// background moving 3 px per frame: frames k, k + 1 and the truth at k + f.
struct MovingFace {
  Image before, after, truth;
  std::vector<bool> face;  // the truth's face coverage
};

MovingFace moving_face(const FaceModel& model, const FlowTopology& topology,
                       const Eigen::Matrix3Xd& shape, double f) {
  test::FaceScene scene;
  const Pose start = test::centred_pose(scene, -2);
  Pose end = test::centred_pose(scene, 0);
  end.translation += Eigen::Vector2d(4, 2);
  const Pose middle = interpolate_pose(start, end, f);
  const auto at = [&](const Pose& pose, double shift) {
    test::FaceScene moved = scene;
    moved.background_shift = shift;
    return test::render_textured_face(model, topology, shape, pose, moved);
  };
  MovingFace faces{at(start, 0), at(end, 3), at(middle, 3 * f), {}};
  faces.face = test::face_coverage(topology, shape, middle, scene);
  return faces;
}

TEST_F(FrameInterpolationTest, HalfWayMatchesTheFaceRenderedAtTheMidpointPose) {
  const MovingFace faces = moving_face(*model_, *topology_, shape(0.4), 0.5);
  const FrameInterpolationPlan plan =
      plan_frame_interpolation(view_of(faces.before), view_of(faces.after));
  Image out = faces.before;
  render_interpolated_frame(view_of(faces.before), view_of(faces.after), 0.5, plan, view_of(out),
                            out.data_window);
  const std::vector<bool> inside =
      test::erode(faces.face, faces.truth.data_window.width, faces.truth.data_window.height, 3);
  const double interpolated = test::psnr(out, faces.truth, inside);
  // Against the nearer real frame (what the paper's whole-frame DTW shows): the motion alone.
  const double nearest = test::psnr(faces.before, faces.truth, inside);
  std::printf("PSNR inside the eroded face: interpolated %.1f dB, frame k %.1f dB\n", interpolated,
              nearest);
  EXPECT_GE(interpolated, 30.0);
  EXPECT_GT(interpolated, nearest + 6);
}

TEST_F(FrameInterpolationTest, WholeFramesAreTheSourceBitForBitAndTilesTheWhole) {
  const MovingFace faces = moving_face(*model_, *topology_, shape(0.2, 0.1), 0.25);
  const FrameInterpolationPlan plan =
      plan_frame_interpolation(view_of(faces.before), view_of(faces.after));
  for (const double f : {0.0, 1.0}) {
    Image out = faces.truth;
    render_interpolated_frame(view_of(faces.before), view_of(faces.after), f, plan, view_of(out),
                              out.data_window);
    const Image& expected = f == 0 ? faces.before : faces.after;
    EXPECT_EQ(
        std::memcmp(out.pixels.data(), expected.pixels.data(), out.pixels.size() * sizeof(float)),
        0)
        << f;
  }
  // Tiles of any size give the whole frame's pixels.
  Image whole = faces.before, tiled = faces.before;
  render_interpolated_frame(view_of(faces.before), view_of(faces.after), 0.25, plan, view_of(whole),
                            whole.data_window);
  const Rect& all = tiled.data_window;
  for (int y = 0; y < all.height; y += 50)
    for (int x = 0; x < all.width; x += 70)
      render_interpolated_frame(view_of(faces.before), view_of(faces.after), 0.25, plan,
                                view_of(tiled), intersect({x, y, 70, 50}, all));
  EXPECT_EQ(
      std::memcmp(whole.pixels.data(), tiled.pixels.data(), whole.pixels.size() * sizeof(float)),
      0);
  EXPECT_THROW(render_interpolated_frame(view_of(faces.before), view_of(faces.after), 1.5, plan,
                                         view_of(tiled), all),
               Error);
}

}  // namespace
}  // namespace mien
