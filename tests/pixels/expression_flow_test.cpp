// Expression Flow (Eq. 24): the flow at vertices against the analytic difference, pose
// translations, the residual limit, tiling, and the warp of a rendered face against the
// direct rendering of the target.
#include "mien/pixels/expression_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "face_render.hpp"
#include "mien/image/warp.hpp"
#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

class ExpressionFlowTest : public test::FaceModelFixture {
 protected:
  static Image flow_image(const FlowMesh& mesh, const test::FaceScene& scene) {
    Image flow;
    flow.data_window = flow.display_window = {0, 0, scene.width, scene.height};
    flow.channels = {"R", "G", "B", "A"};
    flow.pixels.assign(flow.value_count(), -7.0f);  // anything the renderer must overwrite
    render_expression_flow(*topology_, mesh, view_of(flow), flow.data_window);
    return flow;
  }
};

TEST_F(ExpressionFlowTest, TopologyClosesTheEyesAndTheMouth) {
  // ICT's face area has an outline and holes for both eyes and the mouth.
  EXPECT_GE(topology_->holes().size(), 3u);
  EXPECT_EQ(topology_->vertex_count(), model_->vertex_count() + static_cast<int>(topology_->holes().size()));
  // The neck is left out: the lowest vertex of the mean face (far down the neck) is in no
  // triangle, the chin (iBUG 8) is.
  const Eigen::Matrix3Xd mean_face = model_->shape(model_->neutral_expression(), model_->mean_identity());
  Eigen::Index lowest = 0;
  mean_face.row(1).minCoeff(&lowest);
  const int chin = model_->landmarks_ibug68()[8];
  bool lowest_used = false, chin_used = false;
  for (Eigen::Index t = 0; t < topology_->triangles().cols(); ++t)
    for (int k = 0; k < 3; ++k) {
      lowest_used |= topology_->triangles()(k, t) == lowest;
      chin_used |= topology_->triangles()(k, t) == chin;
      ASSERT_LT(topology_->triangles()(k, t), topology_->vertex_count());
    }
  EXPECT_FALSE(lowest_used);
  EXPECT_TRUE(chin_used);
}

TEST_F(ExpressionFlowTest, FlowAtProjectedVerticesIsTheAnalyticEq24Difference) {
  const test::FaceScene scene;
  FlowFaces faces{shape(0.1), test::centred_pose(scene, 5), shape(0.7, 0.2), test::centred_pose(scene, -3)};
  faces.source_pose.translation += Eigen::Vector2d(4.3, -2.1);
  ExpressionFlowOptions unlimited;
  unlimited.max_residual_cm = 0;
  // Frontal vertices no other part of the face can hide: nose tip, mouth corners, chin, brows.
  for (const int landmark : {30, 48, 54, 8, 19, 24, 33, 51, 57}) {
    const int vertex = model_->landmarks_ibug68()[landmark];
    // Eq. 24 as a backward displacement: where the vertex is in frame j minus where it is in t.
    FlowFaces placed = faces;
    const Eigen::Vector2d target_at = project(placed.target_pose, placed.target_shape.col(vertex));
    // Move both poses so the vertex's target position falls on a pixel centre exactly.
    const Eigen::Vector2d offset = (target_at.array().floor() + 0.5).matrix() - target_at;
    placed.target_pose.translation += offset;
    placed.source_pose.translation += offset;
    const Eigen::Vector2d analytic = project(placed.source_pose, placed.source_shape.col(vertex)) -
                                     project(placed.target_pose, placed.target_shape.col(vertex));
    const FlowMesh mesh = build_flow_mesh(*topology_, placed, unlimited);
    const Eigen::Vector2d pixel = project(placed.target_pose, placed.target_shape.col(vertex));
    const int x = static_cast<int>(std::floor(pixel.x())), y = static_cast<int>(std::floor(pixel.y()));
    Image flow;
    flow.data_window = flow.display_window = {0, 0, scene.width, scene.height};
    flow.channels = {"R", "G", "B", "A"};
    flow.pixels.assign(flow.value_count(), 0.0f);
    render_expression_flow(*topology_, mesh, view_of(flow), Rect{x, y, 1, 1});
    EXPECT_GT(flow.at(x, y, 3), 0.99f) << "landmark " << landmark;
    EXPECT_NEAR(flow.at(x, y, 0), analytic.x(), 1e-3) << "landmark " << landmark;
    EXPECT_NEAR(flow.at(x, y, 1), analytic.y(), 1e-3) << "landmark " << landmark;
    EXPECT_GT(analytic.norm(), 1.0);  // the test moves the face, so it can fail
  }
}

TEST_F(ExpressionFlowTest, APureTranslationOfThePoseGivesAConstantField) {
  const test::FaceScene scene;
  const Eigen::Matrix3Xd face = shape(0.4);
  FlowFaces faces{face, test::centred_pose(scene, 12), face, test::centred_pose(scene, 12)};
  faces.source_pose.translation += Eigen::Vector2d(6.25, -3.5);
  const Image flow = flow_image(build_flow_mesh(*topology_, faces), scene);
  int covered = 0;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      if (flow.at(x, y, 3) <= 0) {
        EXPECT_EQ(flow.at(x, y, 0), 0.0f);
        continue;
      }
      ++covered;
      ASSERT_NEAR(flow.at(x, y, 0), 6.25, 1e-3) << x << "," << y;
      ASSERT_NEAR(flow.at(x, y, 1), -3.5, 1e-3) << x << "," << y;
      ASSERT_EQ(flow.at(x, y, 2), 0.0f);
    }
  EXPECT_GT(covered, 20000);  // a face 200 px wide
}

TEST_F(ExpressionFlowTest, TheResidualLimitRollsOffSmoothlyAndHolds) {
  const test::FaceScene scene;
  const Pose pose = test::centred_pose(scene);
  const FlowFaces faces{shape(0.0), pose, shape(2.5, 1.5), pose};  // far beyond any smile
  ExpressionFlowOptions limited;
  limited.max_residual_cm = 0.5;
  ExpressionFlowOptions unlimited;
  unlimited.max_residual_cm = 0;
  const FlowMesh a = build_flow_mesh(*topology_, faces, limited), b = build_flow_mesh(*topology_, faces, unlimited);
  const double limit_px = 0.5 * pose.scale;
  double longest_limited = 0, longest_unlimited = 0;
  for (Eigen::Index v = 0; v < a.target.cols(); ++v) {
    const double la = (a.target.col(v).head<2>() - a.source.col(v)).norm();
    const double lb = (b.target.col(v).head<2>() - b.source.col(v)).norm();
    longest_limited = std::max(longest_limited, la);
    longest_unlimited = std::max(longest_unlimited, lb);
    EXPECT_LE(la, lb + 1e-9);
    if (lb < 0.2 * limit_px) {
      EXPECT_NEAR(la, lb, 1e-3 * lb + 1e-9);  // small residuals kept
    }
  }
  EXPECT_LE(longest_limited, limit_px + 1e-9);
  EXPECT_GT(longest_unlimited, 2 * limit_px);
}

TEST_F(ExpressionFlowTest, TilesAndBottomUpMemoryGiveThePixelsOfTheWholeFrame) {
  const test::FaceScene scene;
  const FlowFaces faces{shape(0.2), test::centred_pose(scene, 8), shape(0.8, 0.3), test::centred_pose(scene, -6)};
  const FlowMesh mesh = build_flow_mesh(*topology_, faces);
  const Image whole = flow_image(mesh, scene);

  Image tiled = whole;
  std::fill(tiled.pixels.begin(), tiled.pixels.end(), -1.0f);
  // A bottom-up view of the same memory: data points at the top row, stride negative.
  std::vector<float> bottom_up(tiled.pixels.size(), -1.0f);
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(scene.width) * 4 * sizeof(float);
  ImageView flipped{bottom_up.data() + static_cast<size_t>(scene.height - 1) * scene.width * 4,
                    {0, 0, scene.width, scene.height}, -row, 4};
  for (int ty = 0; ty < scene.height; ty += 97)
    for (int tx = 0; tx < scene.width; tx += 61) {
      const Rect tile = intersect({tx, ty, 61, 97}, {0, 0, scene.width, scene.height});
      render_expression_flow(*topology_, mesh, view_of(tiled), tile);
      render_expression_flow(*topology_, mesh, flipped, tile);
    }
  EXPECT_EQ(std::memcmp(whole.pixels.data(), tiled.pixels.data(), whole.pixels.size() * sizeof(float)), 0);
  for (int y = 0; y < scene.height; ++y)
    ASSERT_EQ(std::memcmp(whole.pixels.data() + static_cast<size_t>(y) * scene.width * 4,
                          bottom_up.data() + static_cast<size_t>(scene.height - 1 - y) * scene.width * 4,
                          static_cast<size_t>(scene.width) * 4 * sizeof(float)),
              0)
        << "row " << y;
}

// The paper's check of the expression flow: warping frame j's rendering to the target must
// look like the target rendered directly.
void expect_warp_matches_direct_rendering(const FaceModel& model, const FlowTopology& topology,
                                          const FlowFaces& faces, double min_psnr, const char* what) {
  const test::FaceScene scene;
  const Image source = test::render_textured_face(model, topology, faces.source_shape, faces.source_pose, scene);
  const Image direct = test::render_textured_face(model, topology, faces.target_shape, faces.target_pose, scene);
  ExpressionFlowOptions unlimited;
  unlimited.max_residual_cm = 0;
  Image flow;
  flow.data_window = flow.display_window = {0, 0, scene.width, scene.height};
  flow.channels = {"R", "G", "B", "A"};
  flow.pixels.assign(flow.value_count(), 0.0f);
  render_expression_flow(topology, build_flow_mesh(topology, faces, unlimited), view_of(flow), flow.data_window);
  Image warped = direct;
  warp_through_flow(view_of(source), view_of(flow), 4, view_of(warped), warped.data_window);

  // The skin only: the caps over the eyes and the mouth stand in for what a real face shows
  // there (eyeballs, teeth), which no warp of another expression can make; DTW supplies it.
  const std::vector<bool> inside = test::erode(
      test::face_coverage(topology, faces.target_shape, faces.target_pose, scene, true), scene.width, scene.height, 2);
  const std::vector<bool>& mask = inside;
  const double warped_psnr = test::psnr(warped, direct, mask);
  const double unwarped_psnr = test::psnr(source, direct, mask);
  std::printf("%s: PSNR of the warp against the direct rendering %.1f dB (unwarped source %.1f dB)\n", what,
              warped_psnr, unwarped_psnr);
  EXPECT_GE(warped_psnr, min_psnr) << what;
  EXPECT_LT(unwarped_psnr, min_psnr - 5) << what << ": the faces differ too little for the test to mean anything";
}

TEST_F(ExpressionFlowTest, WarpingTheSourceRenderingGivesTheTargetRendering) {
  const test::FaceScene scene;
  expect_warp_matches_direct_rendering(
      *model_, *topology_, {shape(0.1), test::centred_pose(scene), shape(0.9, 0.25), test::centred_pose(scene)}, 30,
      "same pose, smile 0.1 -> 0.9");
}

TEST_F(ExpressionFlowTest, WarpingAcrossTenDegreesOfYawGivesTheTargetRendering) {
  const test::FaceScene scene;
  expect_warp_matches_direct_rendering(
      *model_, *topology_, {shape(0.1), test::centred_pose(scene, 0), shape(0.9, 0.25), test::centred_pose(scene, 10)},
      30, "yaw 0 -> 10 degrees, smile 0.1 -> 0.9");
}

}  // namespace
}  // namespace mien
