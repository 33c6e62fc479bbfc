// The bilinear model in ICT's own identity coordinates (IdentitySpace::ict_modes).
//
// The sampled route takes its identity modes from an HOSVD of the training identities, so it can
// represent at most the span of the identities it drew (49 of ICT's 100 dimensions, truncated to
// 13): 2.1 mm RMS on held-out ICT identities. Here γ = [1, w] are ICT's own weights on its first
// I − 1 PCA modes, known for every training identity, and the core is the least-squares fit of the
// transferred shapes T (3N × 54 × M) in that basis:
//     T(r, :, :) ≈ B V_r Gᵀ,  B = the 54 × E expression coefficients (mode-2 HOSVD of T),
//                             G = [1, w_i] (M × I), V_r = B⁺ T(r, :, :) G (GᵀG)⁻¹.
// The neutral is then exact in the kept modes (it is linear in w), and each expression's shape
// still depends on the identity through deformation transfer, to first order in w. T is never
// held whole: per identity, its mode-2 Gram and its moments T(r, :, :) G are accumulated
// (3N × 54 × I), so memory grows with I, not with the number of training identities.
#include <Eigen/Dense>

#include <cmath>

#include "mien/base/error.hpp"
#include "model/build_parts.hpp"

namespace mien::model_build {

FaceModel build_ict_identity_model(const IctFaceKit& kit, const ModelBuildOptions& options,
                                   ModelBuildReport* report) {
  const int n = static_cast<int>(kit.neutral.cols());
  const int rows = 3 * n;
  const int ict_modes = static_cast<int>(kit.identity_modes.size());
  const int I = options.identity_modes, E = options.expression_modes;
  const int M = options.training_identities;
  const int S = kShapesPerIdentity;
  if (I < 1 || I - 1 > ict_modes)
    throw Error({{}, {}, "identity_modes"}, "ICT identity space: 1 + at most " +
                                                std::to_string(ict_modes) + " ICT modes, not " +
                                                std::to_string(I));
  if (M < I)
    throw Error({{}, {}, "training_identities"},
                std::to_string(M) + " cannot determine " + std::to_string(I) +
                    " identity coordinates (the least squares needs at least as many identities)");
  if (E < 1 || E > S) throw Error({{}, {}, "expression_modes"}, "must be 1 to 54");
  if (static_cast<int>(kit.expression_deltas.size()) + 1 != S)
    throw Error({{}, {}, "expressions"}, "expected ICT's 53 expressions");

  // Training identities: the mean, then weights ~ N(0, 1) on the kept modes only (the others
  // would be noise to the regression; the held-out identities use all 100).
  const Eigen::MatrixXd weights = sample_identity_weights(M, I - 1, options.seed);
  Eigen::MatrixXd G(M, I);
  G.col(0).setOnes();
  G.rightCols(I - 1) = weights;

  Eigen::MatrixXd gram2 = Eigen::MatrixXd::Zero(S, S);
  std::vector<double> moments(static_cast<size_t>(rows) * S * I, 0.0);  // (r, e, j)
  double total_energy = 0;
  Eigen::MatrixXd shapes(S, rows);  // one identity's 54 shapes, one per row
  for (int i = 0; i < M; ++i) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(ict_modes);
    w.head(I - 1) = weights.row(i).transpose();
    const auto transferred = transfer_expressions(kit, w);
    for (int k = 0; k < S; ++k)
      shapes.row(k) = Eigen::Map<const Eigen::RowVectorXd>(transferred[k].data(), rows);
    gram2.noalias() += shapes * shapes.transpose();
    total_energy += shapes.squaredNorm();
    const Eigen::RowVectorXd g = G.row(i);
    for (int r = 0; r < rows; ++r) {
      double* out = moments.data() + static_cast<size_t>(r) * S * I;
      for (int k = 0; k < S; ++k) {
        const double value = shapes(k, r);
        for (int j = 0; j < I; ++j) out[k * I + j] += value * g(j);
      }
    }
  }

  // Expression modes: the mode-2 HOSVD factor, scaled as in the sampled route so that the
  // neutral's β0 = 1 (the fit's gauge) and the training expressions have unit mean square.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram2);
  const Eigen::MatrixXd u2 = eigen.eigenvectors().rowwise().reverse().leftCols(E);
  const Eigen::VectorXd energy2 = eigen.eigenvalues().reverse().cwiseMax(0.0);
  const double neutral_beta0 = std::sqrt(static_cast<double>(S)) * u2(0, 0);
  const Eigen::MatrixXd betas = std::sqrt(static_cast<double>(S)) * u2 / neutral_beta0;  // S × E
  if ((betas.col(0).array() < 0.5).any() || (betas.col(0).array() > 2.0).any())
    throw Error({{}, {}, "gauge"},
                "the first expression mode is not the mean face for every expression; cannot "
                "fix beta0 = 1");
  // B = c u2 with c = √S / β0(neutral), so B⁺ = u2ᵀ / c and BᵀB = c² 1.
  const double c = std::sqrt(static_cast<double>(S)) / neutral_beta0;
  const Eigen::LDLT<Eigen::MatrixXd> gtg(G.transpose() * G);
  if (gtg.info() != Eigen::Success || gtg.vectorD().minCoeff() <= 1e-9 * gtg.vectorD().maxCoeff())
    throw Error({{}, {}, "training_identities"}, "the identity weights are degenerate");
  const Eigen::MatrixXd gtg_matrix = G.transpose() * G;

  FaceModel model;
  FaceModelData fields(model);
  fields.layout() = ModelLayout::bilinear;
  fields.expression_modes() = E;
  fields.identity_modes() = I;
  fields.mean() = Eigen::VectorXf::Zero(rows);
  fields.core().resize(static_cast<size_t>(rows) * E * I);
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  double fitted_energy = 0;  // ‖B V Gᵀ‖²: the fit is an orthogonal projection of T
  for (int r = 0; r < rows; ++r) {
    const Eigen::Map<const RowMatrix> moment(moments.data() + static_cast<size_t>(r) * S * I, S, I);
    const RowMatrix v = gtg.solve((u2.transpose() * moment / c).transpose()).transpose();  // E × I
    fitted_energy += c * c * (v * gtg_matrix * v.transpose()).trace();
    Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        fields.core().data() + static_cast<size_t>(r) * E * I, E, I) = v.cast<float>();
  }
  fields.neutral_expression() = betas.row(0).transpose();
  fields.named_expressions() = betas.bottomRows(S - 1);
  fields.training_identities() = G;
  fields.mean_identity() = G.row(0).transpose();
  fill_topology(fields, kit);

  ModelBuildReport local;
  ModelBuildReport& out = report ? *report : local;
  out.expression_energy = energy2.tail(S - 1) / energy2.tail(S - 1).sum();
  out.kept_expression_energy = out.expression_energy.head(E - 1).sum();
  // Identity "energy": ICT's own modes' share of its identity variance (w ~ N(0, 1)).
  Eigen::VectorXd ict_energy(ict_modes);
  for (int j = 0; j < ict_modes; ++j) ict_energy(j) = kit.identity_modes[j].squaredNorm();
  out.identity_energy = ict_energy / ict_energy.sum();
  out.kept_identity_energy = out.identity_energy.head(I - 1).sum();
  out.gauge_scale_spread = 0;  // γ0 = 1 for every identity by construction
  out.training_rms_mm =
      10.0 * std::sqrt(std::max(0.0, total_energy - fitted_energy) / (double(S) * M * n));
  measure_finished_model(kit, model, options, out);
  fields.metadata_json() = bilinear_metadata(kit, options, out);
  return model;
}

}  // namespace mien::model_build
