// The fit's cache of model rows at the candidate vertices (core/src/fit/candidate_rows.hpp)
// against the model's own row-restricted evaluation, in both layouts.
#include "fit/candidate_rows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mien/model/model_file.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

// Relative to b, or absolute where b is 0 (the default model's mean rows: it is uncentred).
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1.0);
}

TEST(FitCandidateRowsTest, EqualsTheModelsRowsInBothLayouts) {
  for (const char* name : {"default", "additive50"}) {
    const FaceModel model = read_face_model(test::model_path(name).string());
    std::vector<int> candidates = model.landmarks_ibug68();
    candidates.insert(candidates.end(), model.contour_right().begin(), model.contour_right().end());
    const fitting::CandidateRows rows(model, candidates);

    std::mt19937 random(11);
    std::normal_distribution<double> normal(0, 1);
    Eigen::VectorXd beta(model.expression_modes()), gamma(model.identity_modes());
    for (auto* v : {&beta, &gamma})
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = normal(random);
    // A frame's landmark vertices: some of the landmarks, then chain vertices, out of order.
    const std::vector<int> frame = {candidates[30], model.contour_right()[3], candidates[0],
                                    candidates[48], model.contour_right().back()};
    const fitting::CandidateRows& at = rows.for_identity(gamma);
    SCOPED_TRACE(name);
    Eigen::MatrixXd transposed;
    at.expression_basis_transposed(frame, transposed);
    EXPECT_LT(relative(transposed, model.expression_basis(gamma, frame).transpose()), 1e-12);
    EXPECT_LT(relative(at.mean_rows(frame), model.mean_rows(frame)), 1e-12);
    EXPECT_LT(relative(at.vertices(beta, frame), model.vertices(beta, gamma, frame)), 1e-12);
    EXPECT_LT(relative(at.identity_basis(beta, frame), model.identity_basis(beta, frame)), 1e-12);
    // A vertex outside the candidates falls back to the model.
    const std::vector<int> outside = {candidates[30], model.contour_left()[2]};
    EXPECT_LT(relative(at.identity_basis(beta, outside), model.identity_basis(beta, outside)),
              1e-12);
    at.expression_basis_transposed(outside, transposed);
    EXPECT_LT(relative(transposed, model.expression_basis(gamma, outside).transpose()), 1e-12);
  }
}

TEST(FitCandidateRowsTest, BatchedIdentityRowsEqualThoseOfEachFrame) {
  const FaceModel model = read_face_model(test::model_path("default").string());
  std::vector<int> candidates = model.landmarks_ibug68();
  candidates.insert(candidates.end(), model.contour_right().begin(), model.contour_right().end());
  const fitting::CandidateRows rows(model, candidates);
  std::mt19937 random(5);
  std::normal_distribution<double> normal(0, 1);
  // Seven frames; landmark 3 moves along the chain in some of them, as contours do. Landmarks
  // 0-2 stay on consecutive candidates (one product for the three) and landmark 4 on one
  // elsewhere.
  std::vector<Eigen::VectorXd> beta(7, Eigen::VectorXd(model.expression_modes()));
  std::vector<std::vector<int>> vertices(
      7, {candidates[30], candidates[31], candidates[32], candidates[0], candidates[8]});
  for (int t = 0; t < 7; ++t) {
    for (Eigen::Index i = 0; i < beta[t].size(); ++i) beta[t](i) = normal(random);
    if (t % 3 == 1) vertices[t][3] = model.contour_right()[t];
  }
  Eigen::MatrixXd batch;
  rows.identity_bases_transposed(beta, vertices, 2, 7, batch);  // frames 2..6
  ASSERT_EQ(batch.cols(), 5);
  for (int t = 2; t < 7; ++t)
    EXPECT_LT(relative(rows.batch_frame(batch, t - 2),
                       model.identity_basis(beta[t], vertices[t]).transpose()),
              1e-12)
        << "frame " << t;
  // A frame with a vertex outside the candidates: the whole batch falls back, same rows.
  vertices[4][1] = model.contour_left()[2];
  rows.identity_bases_transposed(beta, vertices, 2, 7, batch);
  EXPECT_LT(relative(rows.batch_frame(batch, 2),
                     model.identity_basis(beta[4], vertices[4]).transpose()),
            1e-12);
}

}  // namespace
}  // namespace mien
