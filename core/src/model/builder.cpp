#include "mien/model/builder.hpp"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "mien/base/error.hpp"
#include "mien/model/deformation_transfer.hpp"
#include "mien/model/hosvd.hpp"
#include "model/build_parts.hpp"

namespace mien {
namespace {

using model_build::kShapesPerIdentity;
constexpr uint32_t kHeldOutSeedOffset = 0x5eed;

Eigen::Matrix3Xd identity_neutral(const IctFaceKit& kit, const Eigen::VectorXd& weights) {
  Eigen::Matrix3Xd shape = kit.neutral;
  for (Eigen::Index j = 0; j < weights.size(); ++j) shape += weights(j) * kit.identity_modes[j];
  return shape;
}

std::vector<int> all_vertices(int count) {
  std::vector<int> ids(count);
  for (int v = 0; v < count; ++v) ids[v] = v;
  return ids;
}

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

namespace model_build {

void fill_topology(FaceModelData& data, const IctFaceKit& kit) {
  data.triangles() = kit.triangles;
  data.landmarks() = kit.landmarks_ibug68;
  data.contour_right() = kit.contour_right;
  data.contour_left() = kit.contour_left;
  data.expression_names() = kit.expression_names;
}

void measure_finished_model(const IctFaceKit& kit, const FaceModel& model,
                            const ModelBuildOptions& options, ModelBuildReport& out) {
  const int n = static_cast<int>(kit.neutral.cols());
  const int ict_modes = static_cast<int>(kit.identity_modes.size());
  {
    // Transfer onto ICT's own neutral must give back ICT's deltas.
    const auto self = transfer_expressions(kit, Eigen::VectorXd::Zero(ict_modes));
    double worst = 0;
    for (size_t k = 0; k < kit.expression_deltas.size(); ++k)
      worst = std::max(
          worst,
          (self[k + 1] - kit.neutral - kit.expression_deltas[k]).colwise().norm().maxCoeff());
    out.transfer_self_error_mm = 10.0 * worst;
  }
  {
    const Eigen::VectorXd gamma = model.mean_identity();
    const Eigen::Matrix3Xd neutral = model.shape(model.neutral_expression(), gamma);
    double error_squared = 0, delta_squared = 0;
    for (size_t k = 0; k < kit.expression_deltas.size(); ++k) {
      const Eigen::Matrix3Xd delta =
          model.shape(model.named_expression(static_cast<int>(k)), gamma) - neutral;
      error_squared += (delta - kit.expression_deltas[k]).squaredNorm();
      delta_squared += kit.expression_deltas[k].squaredNorm();
    }
    out.expression_delta_rms_mm =
        10.0 * std::sqrt(error_squared / (kit.expression_deltas.size() * n));
    out.expression_delta_relative = std::sqrt(error_squared / delta_squared);
  }
  // Held-out identities use all of ICT's modes, whichever route and however many the model keeps.
  double held_out_squared = 0;
  const Eigen::MatrixXd held_out = sample_identity_weights(
      options.held_out_identities + 1, ict_modes, options.seed + kHeldOutSeedOffset);
  for (int h = 1; h <= options.held_out_identities; ++h) {
    const double rms =
        reconstruction_rms_mm(model, transfer_expressions(kit, held_out.row(h).transpose()));
    held_out_squared += rms * rms;
  }
  out.held_out_rms_mm =
      options.held_out_identities ? std::sqrt(held_out_squared / options.held_out_identities) : 0;
}

std::string bilinear_metadata(const IctFaceKit& kit, const ModelBuildOptions& options,
                              const ModelBuildReport& out) {
  const bool ict = options.identity_space == IdentitySpace::ict_modes;
  nlohmann::json meta = {
      {"name", "mien-bilinear"},
      {"layout", "bilinear"},
      {"source", "ICT-FaceKit FaceXModel (ICT Face Model Light, MIT)"},
      {"region_vertices", kit.neutral.cols()},
      {"units", "cm"},
      {"options",
       {{"identity_space", ict ? "ict_modes" : "sampled"},
        {"training_identities", options.training_identities},
        {"expression_modes", options.expression_modes},
        {"identity_modes", options.identity_modes},
        {"seed", options.seed}}},
      {"expression_energy", to_vector(out.expression_energy)},
      {"identity_energy", to_vector(out.identity_energy)},
      {"kept_expression_energy", out.kept_expression_energy},
      {"kept_identity_energy", out.kept_identity_energy},
      {"gauge_scale_spread", out.gauge_scale_spread},
      {"training_rms_mm", out.training_rms_mm},
      {"held_out_rms_mm", out.held_out_rms_mm},
      {"held_out_identities", options.held_out_identities},
      {"transfer_self_error_mm", out.transfer_self_error_mm},
      {"expression_delta_rms_mm", out.expression_delta_rms_mm},
      {"expression_delta_relative", out.expression_delta_relative},
  };
  return meta.dump(1);
}

}  // namespace model_build

using model_build::fill_topology;

Eigen::MatrixXd sample_identity_weights(int count, int modes, uint32_t seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(count, modes);
  for (int i = 1; i < count; ++i)
    for (int j = 0; j < modes; ++j) weights(i, j) = normal(generator);
  return weights;
}

std::vector<Eigen::Matrix3Xd> transfer_expressions(const IctFaceKit& kit,
                                                   const Eigen::VectorXd& identity_weights) {
  const Eigen::Matrix3Xd target = identity_neutral(kit, identity_weights);
  const DeformationTransfer transfer(kit.neutral, target, kit.triangles, kit.rigid_vertices);
  std::vector<Eigen::Matrix3Xd> shapes{target};
  for (const auto& delta : kit.expression_deltas)
    shapes.push_back(transfer.transfer(kit.neutral + delta));
  return shapes;
}

FaceModel build_bilinear_model(const IctFaceKit& kit, const ModelBuildOptions& options,
                               ModelBuildReport* report) {
  if (options.identity_space == IdentitySpace::ict_modes)
    return model_build::build_ict_identity_model(kit, options, report);
  const int n = static_cast<int>(kit.neutral.cols());
  const int rows = 3 * n;
  const int identities = options.training_identities;
  const int ict_modes = static_cast<int>(kit.identity_modes.size());
  if (identities < 2) throw Error({{}, {}, "training_identities"}, "needs at least 2");
  if (static_cast<int>(kit.expression_deltas.size()) + 1 != kShapesPerIdentity)
    throw Error({{}, {}, "expressions"}, "expected ICT's 53 expressions");

  // Data tensor: shape row × expression × identity.
  const Eigen::MatrixXd weights = sample_identity_weights(identities, ict_modes, options.seed);
  Tensor3 data{rows, kShapesPerIdentity, identities, {}};
  data.values.assign(static_cast<size_t>(rows) * kShapesPerIdentity * identities, 0.0);
  for (int i = 0; i < identities; ++i) {
    const auto shapes = transfer_expressions(kit, weights.row(i).transpose());
    for (int k = 0; k < kShapesPerIdentity; ++k)
      for (int r = 0; r < rows; ++r) data(r, k, i) = shapes[k].data()[r];
  }

  // Not centred (s̄ = 0): the first mode of each factor is then the mean face, on which every
  // training shape has a first coordinate close to 1 (see the gauge below).
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(rows);
  double total_energy = 0;
  for (double value : data.values) total_energy += value * value;

  const Hosvd hosvd = truncated_hosvd(data, options.expression_modes, options.identity_modes);
  data.values = {};  // 600 MB at the default sizes: free it before the core is scaled

  const double expression_scale = std::sqrt(static_cast<double>(kShapesPerIdentity));
  const double identity_scale = std::sqrt(static_cast<double>(identities));
  FaceModel model;
  FaceModelData fields(model);
  fields.layout() = ModelLayout::bilinear;
  fields.expression_modes() = options.expression_modes;
  fields.identity_modes() = options.identity_modes;
  fields.mean() = mean.cast<float>();
  // Gauge: s = V ×β β ×γ γ is unchanged by (cβ, γ/c) and scales with β alone and with γ
  // alone, and a fit cannot tell any of that from the camera's scale. So the fit keeps
  // β0 = γ0 = 1 (the mean-face mode), as in the additive layout. To make that the model's
  // own scale: every training identity's γ is divided by its γ0 (it is then represented up
  // to a uniform scale, within 5 % for the default build, head size being unobservable under weak
  // perspective anyway), and all β by the neutral's β0. The expressions keep their exact shapes,
  // with β0 within ±1 % of 1 (jawOpen 0.99, cheekPuff 1.01). The core is scaled so that the neutral
  // mean face keeps its true size.
  Eigen::MatrixXd betas = expression_scale * hosvd.u2;  // 54 × E: row 0 neutral
  Eigen::MatrixXd gammas = identity_scale * hosvd.u3;   // I_train × I: row 0 mean
  const double neutral_beta0 = betas(0, 0);
  const Eigen::VectorXd gamma0 = gammas.col(0);
  betas /= neutral_beta0;
  gammas = gamma0.cwiseInverse().asDiagonal() * gammas;
  const double core_gauge = neutral_beta0 * gamma0(0);
  // Dividing by the first coordinate needs the mean face to dominate that mode for every
  // shape (same sign, comparable size); a tensor where it does not cannot take this gauge.
  if ((betas.col(0).array() < 0.5).any() || (betas.col(0).array() > 2.0).any() ||
      (gamma0.array() / gamma0(0) < 0.5).any() || (gamma0.array() / gamma0(0) > 2.0).any())
    throw Error({{}, {}, "gauge"},
                "the first HOSVD mode is not the mean face for every training shape "
                "(first coordinates differ by more than 2x); cannot fix beta0 = gamma0 = 1");
  fields.core().resize(hosvd.core.values.size());
  double core_energy = 0;
  for (size_t v = 0; v < hosvd.core.values.size(); ++v) {
    core_energy += hosvd.core.values[v] * hosvd.core.values[v];
    fields.core()[v] =
        static_cast<float>(hosvd.core.values[v] * core_gauge / (expression_scale * identity_scale));
  }
  fields.neutral_expression() = betas.row(0).transpose();
  fields.named_expressions() = betas.bottomRows(kShapesPerIdentity - 1);
  fields.training_identities() = gammas;
  fields.mean_identity() = gammas.row(0).transpose();
  fill_topology(fields, kit);

  ModelBuildReport local;
  ModelBuildReport& out = report ? *report : local;
  // Energies of the modes after the first (the mean face): the variation the modes hold, as
  // fractions of all the variation (the uncentred first mode holds over 99.9 % of the energy).
  const auto variation = [](const Eigen::VectorXd& energy) {
    return Eigen::VectorXd(energy.tail(energy.size() - 1) / energy.tail(energy.size() - 1).sum());
  };
  out.expression_energy = variation(hosvd.energy2);
  out.identity_energy = variation(hosvd.energy3);
  out.kept_expression_energy = out.expression_energy.head(options.expression_modes - 1).sum();
  out.kept_identity_energy = out.identity_energy.head(options.identity_modes - 1).sum();
  // The uniform scale at which each training identity is represented (1 / γ0, relative to the
  // mean identity): how far from 1 the gauge moves any of them.
  out.gauge_scale_spread = (gamma0(0) * gamma0.cwiseInverse().array() - 1.0).abs().maxCoeff();
  // The truncation is an orthogonal projection of the tensor, so its squared error
  // is the energy the core does not hold.
  const double shapes = static_cast<double>(kShapesPerIdentity) * identities;
  out.training_rms_mm = 10.0 * std::sqrt(std::max(0.0, total_energy - core_energy) / (shapes * n));
  model_build::measure_finished_model(kit, model, options, out);
  fields.metadata_json() = model_build::bilinear_metadata(kit, options, out);
  return model;
}

FaceModel build_additive_model(const IctFaceKit& kit, int identity_modes) {
  const int n = static_cast<int>(kit.neutral.cols());
  const size_t rows = 3 * static_cast<size_t>(n);
  const int expressions = static_cast<int>(kit.expression_deltas.size());
  if (identity_modes < 0 || identity_modes > static_cast<int>(kit.identity_modes.size()))
    throw Error({{}, {}, "identity_modes"},
                "the ICT data holds " + std::to_string(kit.identity_modes.size()));

  FaceModel model;
  FaceModelData fields(model);
  fields.layout() = ModelLayout::additive;
  fields.expression_modes() = 1 + expressions;
  fields.identity_modes() = 1 + identity_modes;
  fields.mean() = Eigen::Map<const Eigen::VectorXd>(kit.neutral.data(), rows).cast<float>();
  auto& core = fields.core();
  core.resize(rows * (expressions + identity_modes));
  for (size_t r = 0; r < rows; ++r) {
    for (int k = 0; k < expressions; ++k)
      core[r * expressions + k] = static_cast<float>(kit.expression_deltas[k].data()[r]);
    for (int j = 0; j < identity_modes; ++j)
      core[rows * expressions + r * identity_modes + j] =
          static_cast<float>(kit.identity_modes[j].data()[r]);
  }
  Eigen::VectorXd neutral = Eigen::VectorXd::Zero(1 + expressions);
  neutral(0) = 1;
  fields.neutral_expression() = neutral;
  fields.named_expressions() = Eigen::MatrixXd::Zero(expressions, 1 + expressions);
  fields.named_expressions().col(0).setOnes();
  for (int k = 0; k < expressions; ++k) fields.named_expressions()(k, 1 + k) = 1;
  // Training identities: 50 draws with the bilinear model's seed, as γ = [1, w] (the table the
  // additive model has always had; the bilinear default draws more since issue 16).
  constexpr int kAdditiveTrainingIdentities = 50;
  const Eigen::MatrixXd weights = sample_identity_weights(kAdditiveTrainingIdentities,
                                                          identity_modes, ModelBuildOptions{}.seed);
  fields.training_identities() = Eigen::MatrixXd::Ones(weights.rows(), 1 + identity_modes);
  fields.training_identities().rightCols(identity_modes) = weights;
  fields.mean_identity() = fields.training_identities().row(0).transpose();
  fill_topology(fields, kit);
  nlohmann::json meta = {
      {"name", "mien-additive"},
      {"layout", "additive"},
      {"source", "ICT-FaceKit FaceXModel (ICT Face Model Light, MIT)"},
      {"region_vertices", n},
      {"units", "cm"},
      {"options", {{"identity_modes", identity_modes}, {"expressions", expressions}}}};
  fields.metadata_json() = meta.dump(1);
  return model;
}

double reconstruction_rms_mm(const FaceModel& model, const std::vector<Eigen::Matrix3Xd>& shapes) {
  if (static_cast<int>(shapes.size()) != 1 + static_cast<int>(model.expression_names().size()))
    throw Error({{}, {}, "shapes"}, "expected the neutral and every named expression");
  const std::vector<int> ids = all_vertices(model.vertex_count());
  const Eigen::VectorXd mean = model.mean_rows(ids);
  std::vector<Eigen::MatrixXd> bases;
  const int I = model.identity_modes();
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(I, I);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(I);
  for (size_t k = 0; k < shapes.size(); ++k) {
    const Eigen::VectorXd beta =
        k == 0 ? model.neutral_expression() : model.named_expression(static_cast<int>(k - 1));
    bases.push_back(model.identity_basis(beta, ids));
    const Eigen::Map<const Eigen::VectorXd> target(shapes[k].data(), shapes[k].size());
    normal += bases.back().transpose() * bases.back();
    rhs += bases.back().transpose() * (target - mean);
  }
  const Eigen::VectorXd gamma = normal.ldlt().solve(rhs);
  double squared = 0;
  for (size_t k = 0; k < shapes.size(); ++k) {
    const Eigen::Map<const Eigen::VectorXd> target(shapes[k].data(), shapes[k].size());
    const Eigen::VectorXd residual = mean + bases[k] * gamma - target;
    squared += residual.squaredNorm();
  }
  return 10.0 * std::sqrt(squared / (static_cast<double>(shapes.size()) * model.vertex_count()));
}

}  // namespace mien
