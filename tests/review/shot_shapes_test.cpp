// The faces of a fit's and an edit's frames (`mien model render --fit/--retime`): the model's
// shape of exactly that frame's coefficients, and refusals naming the file and the frame.
#include "mien/review/shot_shapes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime.hpp"
#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;

const FaceModel& model() {
  static const FaceModel m = read_face_model(test::model_path("default").string());
  return m;
}

// 20 frames of a jaw opening from shut to fully open, on training identity 2.
FitSidecar jaw_fit() {
  FitSidecar fit;
  fit.model.checksum = model().checksum();
  fit.model.expression_modes = model().expression_modes();
  fit.model.identity_modes = model().identity_modes();
  fit.first_frame = 1001;
  fit.last_frame = 1020;
  fit.gamma = model().training_identity(2);
  for (int f = fit.first_frame; f <= fit.last_frame; ++f) {
    FitFrame frame;
    frame.frame = f;
    frame.beta = model().mix_expressions({{"jawOpen", (f - fit.first_frame) / 19.0}});
    fit.frames.push_back(frame);
  }
  return fit;
}

TEST(ShotShapesTest, FittedFaceIsTheModelShapeOfThatFrame) {
  const FitSidecar fit = jaw_fit();
  for (const int f : {1001, 1010, 1020}) {
    const Eigen::Matrix3Xd face = fitted_face(model(), fit, f, "shot.fit.json");
    ASSERT_EQ(face, model().shape(fit.frames[static_cast<size_t>(f - 1001)].beta, fit.gamma)) << f;
  }
  // The picture moves with the frame: the chin (iBUG point 8) drops as the jaw opens.
  const int chin = model().landmarks_ibug68()[8];
  const double shut = fitted_face(model(), fit, 1001, "f").col(chin).y();
  const double open = fitted_face(model(), fit, 1020, "f").col(chin).y();
  EXPECT_GT(shut - open, 1.0) << "cm";
}

TEST(ShotShapesTest, EditedFaceIsTheIdentityEditsTarget) {
  const FitSidecar fit = jaw_fit();
  const EditSpec spec = parse_edit_spec(
      R"({"schema": "mien.edit", "version": 1,
          "edits": [{"type": "identity", "alpha": 0.5, "training_identity": 5}]})",
      "edit.json");
  const RetimeSidecar retime = retime_shot(fit, model(), spec);
  const Eigen::VectorXd gamma =
      fit.gamma + 0.5 * (model().training_identity(5) - fit.gamma);  // §5.3
  for (const int f : {1001, 1015}) {
    const Eigen::Matrix3Xd face = edited_face(model(), retime, f, "shot.retime.json");
    const Eigen::Matrix3Xd expected =
        model().shape(fit.frames[static_cast<size_t>(f - 1001)].beta, gamma);
    EXPECT_LT((face - expected).cwiseAbs().maxCoeff(), 1e-9) << f;
  }
  EXPECT_GT((edited_face(model(), retime, 1001, "r") - fitted_face(model(), fit, 1001, "f"))
                .colwise()
                .norm()
                .maxCoeff(),
            0.1)
      << "cm: the identity edit changes the face";
}

TEST(ShotShapesTest, FramesOutsideTheSidecarsAndOtherModelsAreRefused) {
  FitSidecar fit = jaw_fit();
  try {
    fitted_face(model(), fit, 1021, "shot.fit.json");
    ADD_FAILURE() << "frame 1021 accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "shot.fit.json");
    EXPECT_EQ(error.context().frame, 1021);
    EXPECT_THAT(error.message(), HasSubstr("1001-1020"));
  }
  RetimeSidecar retime = retime_shot(fit, model(),
                                     parse_edit_spec(R"({"schema": "mien.edit", "version": 1,
                          "edits": [{"type": "magnitude", "alpha": 1.0}]})",
                                                     "edit.json"));
  try {
    edited_face(model(), retime, 999, "shot.retime.json");
    ADD_FAILURE() << "frame 999 accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "shot.retime.json");
    EXPECT_EQ(error.context().frame, 999);
  }
  fit.model.checksum ^= 1;
  retime.model.checksum ^= 1;
  try {
    fitted_face(model(), fit, 1001, "shot.fit.json");
    ADD_FAILURE() << "another model's fit accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "shot.fit.json");
    EXPECT_THAT(error.message(), HasSubstr("not with the model given"));
  }
  try {
    edited_face(model(), retime, 1001, "shot.retime.json");
    ADD_FAILURE() << "another model's retime accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, "shot.retime.json");
    EXPECT_THAT(error.message(), HasSubstr("not with the model given"));
  }
}

}  // namespace
}  // namespace mien
