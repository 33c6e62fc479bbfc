#include "mien/review/jaw_width.hpp"

#include "mien/base/error.hpp"

namespace mien {
namespace {

// iBUG-68 jaw points, 0-based (mien/model/face_model.hpp's convention).
constexpr int kFaceRight = 0, kChinRight = 6, kChinLeft = 10, kFaceLeft = 16;

}  // namespace

JawWidth measure_jaw_width(const FaceModel& model, const Eigen::Matrix3Xd& shape) {
  const std::vector<int>& landmarks = model.landmarks_ibug68();
  if (landmarks.size() != 68 || shape.cols() != model.vertex_count())
    throw Error({}, "jaw width: needs the model's 68 landmarks and a shape of its " +
                        std::to_string(model.vertex_count()) + " vertices");
  const auto point = [&](int k) -> Eigen::Vector3d {
    return shape.col(landmarks[static_cast<size_t>(k)]);
  };
  JawWidth width;
  width.chin_cm = (point(kChinRight) - point(kChinLeft)).norm();
  width.face_cm = (point(kFaceRight) - point(kFaceLeft)).norm();
  return width;
}

JawWidth measure_jaw_width(const FaceModel& model, const Eigen::VectorXd& gamma) {
  return measure_jaw_width(model, model.shape(model.neutral_expression(), gamma));
}

}  // namespace mien
