// The chin-width measure that picks Fig. 8's guidance identity: the head's size does not
// count, a wider chin does, and the training identities differ in it.
#include "mien/review/jaw_width.hpp"

#include <gtest/gtest.h>

#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

Eigen::Matrix3Xd mean_face() {
  return model().shape(model().neutral_expression(), model().mean_identity());
}

TEST(JawWidthTest, TheHeadsSizeDoesNotCount) {
  const JawWidth mean = measure_jaw_width(model(), mean_face());
  const JawWidth larger = measure_jaw_width(model(), Eigen::Matrix3Xd(1.3 * mean_face()));
  EXPECT_NEAR(larger.chin_cm, 1.3 * mean.chin_cm, 1e-9);
  EXPECT_NEAR(larger.ratio(), mean.ratio(), 1e-12);
  // A plausible adult face: the jaw 10-16 cm across at the ears, the chin narrower.
  EXPECT_GT(mean.face_cm, 10.0);
  EXPECT_LT(mean.face_cm, 16.0);
  EXPECT_LT(mean.ratio(), 0.8);
  EXPECT_EQ(measure_jaw_width(model(), model().mean_identity()).chin_cm, mean.chin_cm);
}

TEST(JawWidthTest, AWiderChinRaisesTheRatio) {
  // Everything below the mouth widened by 20 %: the chin points move, the ear points do not.
  Eigen::Matrix3Xd face = mean_face();
  const double mouth_y = face.col(model().landmarks_ibug68()[57]).y();
  for (Eigen::Index v = 0; v < face.cols(); ++v)
    if (face(1, v) < mouth_y) face(0, v) *= 1.2;
  const JawWidth mean = measure_jaw_width(model(), mean_face());
  const JawWidth wider = measure_jaw_width(model(), face);
  EXPECT_NEAR(wider.face_cm, mean.face_cm, 1e-12);
  EXPECT_NEAR(wider.ratio() / mean.ratio(), 1.2, 0.01);
}

TEST(JawWidthTest, TrainingIdentitiesDifferInChinWidth) {
  double narrowest = 1e9, widest = 0;
  for (int n = 0; n < model().training_identity_count(); ++n) {
    const double ratio = measure_jaw_width(model(), model().training_identity(n)).ratio();
    narrowest = std::min(narrowest, ratio);
    widest = std::max(widest, ratio);
  }
  // There is a wider chin to steer toward (Fig. 8): at least 5 % wider than the narrowest.
  EXPECT_GT(widest / narrowest, 1.05);
}

}  // namespace
}  // namespace mien
