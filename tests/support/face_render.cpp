#include "face_render.hpp"

#include <cmath>

#include "mien/model/model_file.hpp"
#include "mien/pixels/rasterizer.hpp"
#include "test_support.hpp"

namespace mien::test {
namespace {

Eigen::Matrix3Xd screen_of(const Eigen::Matrix3Xd& vertices, const Pose& pose) {
  Eigen::Matrix3Xd screen(3, vertices.cols());
  screen.topRows<2>() = project(pose, vertices);
  screen.row(2) = (rotation_matrix(pose) * vertices).row(2);
  return screen;
}

Eigen::Vector3d skin_colour(const Eigen::Vector3d& p) {  // p in cm on the mean face
  const double k = 2 * M_PI / 2.5;                         // one period per 2.5 cm
  return {0.5 + 0.4 * std::sin(k * p.x()) * std::cos(0.7 * k * p.y()),
          0.5 + 0.4 * std::sin(k * p.y() + 1.0),
          0.5 + 0.4 * std::cos(k * (p.x() + p.z()) * 0.8)};
}

int cap_triangles(const FlowTopology& topology) {
  int count = 0;
  for (const auto& hole : topology.holes()) count += static_cast<int>(hole.size());
  return count;
}

}  // namespace

FaceModel* FaceModelFixture::model_ = nullptr;
FlowTopology* FaceModelFixture::topology_ = nullptr;

void FaceModelFixture::SetUpTestSuite() {
  model_ = new FaceModel(read_face_model(model_path("default").string()));
  topology_ = new FlowTopology(*model_);
}

void FaceModelFixture::TearDownTestSuite() {
  delete topology_;
  delete model_;
  topology_ = nullptr;
  model_ = nullptr;
}

Eigen::VectorXd FaceModelFixture::smile_beta(double smile, double jaw) {
  return model_->mix_expressions({{"mouthSmile_L", smile}, {"mouthSmile_R", smile}, {"jawOpen", jaw}});
}

Eigen::Matrix3Xd FaceModelFixture::shape(double smile, double jaw) {
  return model_->shape(smile_beta(smile, jaw), model_->mean_identity());
}

Pose centred_pose(const FaceScene& scene, double yaw_degrees) {
  Pose pose;
  pose.scale = 200.0 / 15.0;  // the mean face is about 15 cm wide
  pose.yaw_degrees = yaw_degrees;
  pose.translation = Eigen::Vector2d(0.5 * scene.width, 0.5 * scene.height);
  return pose;
}

Image render_textured_face(const FaceModel& model, const FlowTopology& topology,
                           const Eigen::Matrix3Xd& shape, const Pose& pose, const FaceScene& scene) {
  const Eigen::Matrix3Xd mean_face =
      topology.with_caps(model.shape(model.neutral_expression(), model.mean_identity()));
  const Eigen::Matrix3Xd vertices = topology.with_caps(shape);
  const Raster raster = rasterize(screen_of(vertices, pose), topology.triangles(), scene.width, scene.height);
  Image image;
  image.data_window = image.display_window = {0, 0, scene.width, scene.height};
  image.channels = {"R", "G", "B", "A"};
  image.file_pixel_type = PixelType::float32;
  image.pixels.assign(image.value_count(), 0.0f);
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      Eigen::Vector3d colour;
      const int t = raster.triangle[static_cast<size_t>(y) * scene.width + x];
      if (t >= 0) {
        const Eigen::Vector3f& w = raster.weights[static_cast<size_t>(y) * scene.width + x];
        const Eigen::Matrix3Xi& tri = topology.triangles();
        colour = w.x() * skin_colour(mean_face.col(tri(0, t))) + w.y() * skin_colour(mean_face.col(tri(1, t))) +
                 w.z() * skin_colour(mean_face.col(tri(2, t)));
      } else {  // smooth stripes and blobs: something for the optical flow to hold on to
        const double bx = x + 0.5 - scene.background_shift, by = y + 0.5;
        colour = Eigen::Vector3d(0.3 + 0.2 * std::sin(bx / 9.0) * std::cos(by / 13.0),
                                 0.35 + 0.2 * std::sin((bx + by) / 17.0), 0.4 + 0.15 * std::cos(bx / 23.0));
      }
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = static_cast<float>(colour(c));
      image.at(x, y, 3) = 1.0f;
    }
  return image;
}

std::vector<bool> face_coverage(const FlowTopology& topology, const Eigen::Matrix3Xd& shape,
                                const Pose& pose, const FaceScene& scene, bool skin_only) {
  const Raster raster =
      rasterize(screen_of(topology.with_caps(shape), pose), topology.triangles(), scene.width, scene.height);
  std::vector<bool> mask(raster.triangle.size());
  const int model_triangles = static_cast<int>(topology.triangles().cols()) - cap_triangles(topology);
  for (size_t i = 0; i < mask.size(); ++i)
    mask[i] = raster.triangle[i] >= 0 && (!skin_only || raster.triangle[i] < model_triangles);
  return mask;
}

double psnr(const Image& a, const Image& b, const std::vector<bool>& mask) {
  double sum = 0;
  size_t count = 0;
  for (int y = 0; y < a.data_window.height; ++y)
    for (int x = 0; x < a.data_window.width; ++x) {
      if (!mask[static_cast<size_t>(y) * a.data_window.width + x]) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = a.at(x, y, c) - b.at(x, y, c);
        sum += d * d;
      }
      count += 3;
    }
  return count == 0 ? 0 : 10 * std::log10(1.0 / std::max(1e-20, sum / count));
}

std::vector<bool> erode(const std::vector<bool>& mask, int width, int height, int pixels) {
  std::vector<bool> out(mask.size(), false);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      bool keep = true;
      for (int dy = -pixels; dy <= pixels && keep; ++dy)
        for (int dx = -pixels; dx <= pixels && keep; ++dx) {
          const int sx = x + dx, sy = y + dy;
          keep = sx >= 0 && sy >= 0 && sx < width && sy < height && mask[static_cast<size_t>(sy) * width + sx];
        }
      out[static_cast<size_t>(y) * width + x] = keep;
    }
  return out;
}

}  // namespace mien::test
