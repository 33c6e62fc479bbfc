// A rendered synthetic face for the pixel stages' tests: the model's mesh (with the flow's
// hole caps) drawn at a known pose, expression and identity, coloured per vertex by a 3D
// sine pattern of the vertex's position on the mean face (so the colour sticks to the skin
// as the face moves), over a textured background.
#pragma once

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "mien/image/image.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/pose.hpp"
#include "mien/pixels/expression_flow.hpp"

namespace mien::test {

struct FaceScene {
  int width = 384;
  int height = 384;
  double background_shift = 0;  // moves the background pattern right by this many pixels
};

// The default model and its flow topology, loaded once per test suite, for the suites of
// the pixel stages.
class FaceModelFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  // The mean identity with a smile (mouthSmile_L and _R at `smile`) and the jaw open by `jaw`.
  static Eigen::VectorXd smile_beta(double smile, double jaw = 0);
  static Eigen::Matrix3Xd shape(double smile, double jaw = 0);
  static FaceModel* model_;
  static FlowTopology* topology_;
};

// RGBA float image, premultiplied, alpha 1; the face's colours in [0.1, 0.9].
Image render_textured_face(const FaceModel& model, const FlowTopology& topology,
                           const Eigen::Matrix3Xd& shape, const Pose& pose, const FaceScene& scene);

// The face's coverage (1 where the mesh covers the pixel centre) in the same picture; with
// `skin_only`, where the model's own triangles are in front (not the caps over its holes).
std::vector<bool> face_coverage(const FlowTopology& topology, const Eigen::Matrix3Xd& shape,
                                const Pose& pose, const FaceScene& scene, bool skin_only = false);

// A frontal pose that puts the mean face about 200 px wide at the picture's centre.
Pose centred_pose(const FaceScene& scene, double yaw_degrees = 0);

// PSNR (dB, peak 1) over R, G, B of the pixels where `mask` holds.
double psnr(const Image& a, const Image& b, const std::vector<bool>& mask);

// `mask` shrunk by `pixels` (a pixel stays when every pixel within that Chebyshev distance is set).
std::vector<bool> erode(const std::vector<bool>& mask, int width, int height, int pixels);

}  // namespace mien::test
