// Builds the face models of mien/model/face_model.hpp from the ICT-FaceKit data.
//
// Bilinear, sampled route (IdentitySpace::sampled, the default until issue 16): draw identities
// from ICT's identity PCA (the mean identity first, then weights ~ N(0, 1) with a fixed seed),
// transfer the 53 ICT expressions onto each by deformation transfer, stack the 3N × (1 + 53) ×
// I_train tensor (neutral first) and truncate it, uncentred (s̄ = 0), by HOSVD to E × I modes: the
// first mode of each factor is the mean face. The coefficients are scaled so that the training
// expressions and identities have unit mean square, β_k = √54 U_e(k,:), γ_i = √I_train U_i(i,:), so
// that the unit-Gaussian priors of the paper's Eq. 4-5 sit on the training data's spread; then each
// γ is divided by its first coordinate and all β by the neutral's, so that the fit's β0 = γ0 = 1
// fixes the bilinear model's scale gauge as in the additive layout (identities are then represented
// up to a uniform scale, which the camera absorbs: `gauge_scale_spread`).
//
// ICT identity space (IdentitySpace::ict_modes): γ = [1, w] are ICT's own identity weights
// (its first I − 1 PCA modes) instead of HOSVD modes of the sampled identities; the core is
// the least-squares fit of the transferred shapes given β's expression modes and the known
// w of each training identity (model/ict_identity_model.cpp). The neutral is then exact in the kept
// ICT modes and every expression still depends on the identity (by deformation transfer),
// linearly in w.
//
// Additive: ICT's own linear model embedded exactly (see mien/model/face_model.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mien/model/face_model.hpp"
#include "mien/model/ict_facekit.hpp"

namespace mien {

// Where the bilinear model's identity coordinates γ come from.
enum class IdentitySpace {
  sampled,   // HOSVD modes of the training identities (the mean face first)
  ict_modes  // ICT's own first I − 1 identity modes, γ = [1, w]
};

// The defaults build the default model (docs/model.md, "The identity floor"): ICT's first 50
// identity modes, fitted from 70 identities; the sampled route's was 50 identities and I = 14.
struct ModelBuildOptions {
  IdentitySpace identity_space = IdentitySpace::ict_modes;
  int training_identities = 70;  // the mean identity plus 69 drawn from ICT's identity PCA
  int expression_modes = 40;     // E kept of 54
  int identity_modes = 51;       // I: 1 + ICT modes (ict_modes) or kept of the training identities
  uint32_t seed = 2012;          // for the identity draws
  int held_out_identities = 8;   // drawn with another seed, for the reported generalisation error
};

struct ModelBuildReport {
  // Per mode after the first (the mean face): its fraction of the tensor's variation.
  Eigen::VectorXd expression_energy;
  Eigen::VectorXd identity_energy;
  double kept_expression_energy = 0;  // sum of the kept modes' fractions
  double kept_identity_energy = 0;
  // Largest |scale − 1| at which a training identity is represented once γ0 = 1 (the gauge).
  double gauge_scale_spread = 0;
  double training_rms_mm = 0;  // RMS over vertices of the truncation error, training tensor
  double held_out_rms_mm = 0;  // the same for held-out identities (γ fitted, β of the table)
  double transfer_self_error_mm = 0;  // max vertex error of transferring onto ICT's own neutral
  // The 53 expressions on the mean identity (ICT's own neutral, training identity 0): RMS
  // over vertices and expressions of the model's expression delta (named β minus neutral β)
  // against ICT's delta, in mm and relative to the RMS of ICT's deltas.
  double expression_delta_rms_mm = 0;
  double expression_delta_relative = 0;
};

// ICT identity weights: row 0 zero (the mean identity), then rows ~ N(0, 1), reproducible.
Eigen::MatrixXd sample_identity_weights(int count, int modes, uint32_t seed);

// The neutral and the 53 expressions of the identity with ICT weights w, made by deformation
// transfer from ICT's generic neutral: 54 shapes, 3 × N each.
std::vector<Eigen::Matrix3Xd> transfer_expressions(const IctFaceKit& kit,
                                                   const Eigen::VectorXd& identity_weights);

FaceModel build_bilinear_model(const IctFaceKit& kit, const ModelBuildOptions& options,
                               ModelBuildReport* report = nullptr);

// The exact additive embedding with the first `identity_modes` ICT identity modes.
FaceModel build_additive_model(const IctFaceKit& kit, int identity_modes);

// RMS over vertices (mm) of the best reconstruction of one identity's 54 shapes (neutral
// and the named expressions, in the model's order): γ fitted by least squares, β taken
// from the model's neutral and named-expression table.
double reconstruction_rms_mm(const FaceModel& model, const std::vector<Eigen::Matrix3Xd>& shapes);

}  // namespace mien
