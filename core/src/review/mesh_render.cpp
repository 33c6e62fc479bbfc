#include "mien/review/mesh_render.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "mien/pixels/rasterizer.hpp"

namespace mien {
namespace {

Eigen::Matrix3d yaw_rotation(double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

}  // namespace

MeshView frame_mesh(const Eigen::Matrix3Xd& shape, int width, int height) {
  MeshView view;
  view.width = width;
  view.height = height;
  const Eigen::Vector3d low = shape.rowwise().minCoeff(), high = shape.rowwise().maxCoeff();
  const Eigen::Vector2d extent = (high - low).head<2>();
  view.pixels_per_cm = 0.92 * std::min(width / extent.x(), height / extent.y());
  view.centre_cm = 0.5 * (low + high).head<2>();
  return view;
}

Image render_mesh(const Eigen::Matrix3Xd& shape, const Eigen::Matrix3Xi& triangles,
                  const Eigen::Matrix3Xd& normals, const MeshView& view) {
  const Eigen::Matrix3d rotation = yaw_rotation(view.yaw_degrees);
  // Model: x to the subject's left, y up, z toward the camera. Image: y down.
  Eigen::Matrix3Xd screen(3, shape.cols());
  for (Eigen::Index v = 0; v < shape.cols(); ++v) {
    const Eigen::Vector3d p = rotation * shape.col(v);
    screen(0, v) = 0.5 * view.width + view.pixels_per_cm * (p.x() - view.centre_cm.x());
    screen(1, v) = 0.5 * view.height - view.pixels_per_cm * (p.y() - view.centre_cm.y());
    screen(2, v) = p.z();
  }
  const Raster raster = rasterize(screen, triangles, view.width, view.height);
  const Eigen::Vector3d light = Eigen::Vector3d(-0.35, 0.45, 1.0).normalized();

  Image image;
  image.data_window = image.display_window = {0, 0, view.width, view.height};
  image.channels = {"R", "G", "B", "A"};
  image.file_pixel_type = PixelType::uint8;
  image.pixels.assign(image.value_count(), 0.0f);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const size_t index = static_cast<size_t>(y) * view.width + x;
      const int t = raster.triangle[index];
      if (t < 0) continue;
      const Eigen::Vector3f& w = raster.weights[index];
      Eigen::Vector3d normal =
          rotation * (w.x() * normals.col(triangles(0, t)) + w.y() * normals.col(triangles(1, t)) +
                      w.z() * normals.col(triangles(2, t)));
      if (normal.z() < 0) normal = -normal;  // seen from behind: light the side we see
      const double shade = 0.12 + 0.88 * std::max(0.0, normal.normalized().dot(light));
      const float grey[3] = {static_cast<float>(0.92 * shade), static_cast<float>(0.85 * shade),
                             static_cast<float>(0.80 * shade)};
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = grey[c];
      image.at(x, y, 3) = 1.0f;
    }
  return image;
}

}  // namespace mien
