// How wide a face's chin is, for choosing the guidance identity of an identity edit (§5.3,
// Fig. 8: "a subject in the training data set who has a wider chin"). Measured on the
// neutral face between iBUG-68 jaw landmarks (0-based): the chin between points 6 and 10,
// either side of the chin's tip (8), and the face between 0 and 16, where the jaw line meets
// the ears. Their ratio says whether the chin is wide for that face, whatever its size, so
// a larger head does not count as a wider chin.
#pragma once

#include <Eigen/Core>

#include "mien/model/face_model.hpp"

namespace mien {

struct JawWidth {
  double chin_cm = 0;  // |p6 − p10|
  double face_cm = 0;  // |p0 − p16|
  double ratio() const { return face_cm > 0 ? chin_cm / face_cm : 0; }
};

// Of a shape (3 × N, cm) of `model`'s mesh.
JawWidth measure_jaw_width(const FaceModel& model, const Eigen::Matrix3Xd& shape);
// Of identity γ at the neutral expression.
JawWidth measure_jaw_width(const FaceModel& model, const Eigen::VectorXd& gamma);

}  // namespace mien
