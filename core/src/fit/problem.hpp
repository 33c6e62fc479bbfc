// The pieces of Algorithm 1 the joint fit and its baselines share: the problem (landmarks,
// weights, λ's), the state (γ, β_t, poses, landmark vertices), the energy of Eq. 3-7 and
// one function per step. Private to core/.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fit/candidate_rows.hpp"
#include "mien/fit/banded_solver.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/pose.hpp"

namespace mien::fitting {

struct FrameLandmarks {
  int frame = 0;
  Eigen::Matrix2Xd points;  // 2 × K, image coordinates
  Eigen::VectorXd weights;  // K: group weight × confidence; 0 where there is no landmark
  bool observed = false;    // any weight > 0
};

struct Problem {
  const FaceModel* model = nullptr;
  std::vector<FrameLandmarks> frames;  // consecutive frames, in order
  std::vector<int> initial_vertices;   // K model vertices, one per landmark
  std::vector<int> contour_right;      // landmark indices matched on the right chain
  std::vector<int> contour_left;       // and on the left chain
  // Normals of the chains' vertices on the neutral mean face (3 × chain length): which side
  // of the face a pose turns away, so that a contour landmark is matched only to vertices
  // facing the camera (the visible silhouette, §3.1.2). Empty for the other rules.
  Eigen::Matrix3Xd contour_right_normals;
  Eigen::Matrix3Xd contour_left_normals;
  bool contour_visible_only = false;  // as FitOptions' default rule (chain)
  // λγ, λβ, λ1, λ2 already scaled by σ². λγ counts the shot's observed frames too:
  // λγ (σ² + T σ_b²) (FitOptions::landmark_bias_px), from its two parts below.
  double lambda_identity = 0;
  double identity_prior_noise = 0;      // λγ σ²
  double identity_prior_per_frame = 0;  // λγ σ_b², once per observed frame
  double lambda_expression = 0;
  double lambda_velocity = 0;
  double lambda_acceleration = 0;
  // Where the priors E_β and E_γ are centred: the free parts of the model's neutral
  // expression and mean identity. In the bilinear model s̄ + V ×β β ×γ γ is unchanged by
  // (cβ, γ/c); priors centred at 0 would fix that gauge by balancing Σ_t ‖β_t‖² against
  // ‖γ‖², shrinking β by about T^¼ (5.6× at T = 1,000) away from the scale of the named
  // expressions. Centred here, they hold the fit at the model's own scale. (Zero in the
  // additive layout, whose free parts are the blendshape and identity weights.)
  Eigen::VectorXd expression_centre;
  Eigen::VectorXd identity_centre;
  double huber_px = 0;       // 0: least squares
  int free_begin = 0;        // additive layout: β0 = γ0 = 1 are fixed, the rest is free
  bool fit_identity = true;  // false: γ stays as given (the first-frame baseline)
  bool update_contours = true;

  // The model's rows at the candidate vertices for the state's γ (fit/candidate_rows.hpp).
  CandidateRows candidate_rows;
  const CandidateRows& rows(const Eigen::VectorXd& gamma) const {
    return candidate_rows.for_identity(gamma);
  }

  int frame_count() const { return static_cast<int>(frames.size()); }
  int landmark_count() const { return static_cast<int>(initial_vertices.size()); }
};

struct State {
  Eigen::VectorXd gamma;
  std::vector<Eigen::VectorXd> beta;
  std::vector<Pose> pose;
  std::vector<bool> pose_interpolated;
  std::vector<std::vector<int>> vertices;  // per frame, K landmark vertices
};

struct Energy {
  double fitting = 0;           // E_f (robust)
  double identity_prior = 0;    // λγ E_γ
  double expression_prior = 0;  // λβ E_β
  double temporal = 0;          // E_e
  double total() const { return fitting + identity_prior + expression_prior + temporal; }
};

// Huber's ρ of a residual length r (ρ = r² inside δ), so E_f = ½ Σ w ρ(r); and the IRLS
// weight ρ'(r) / 2r. With δ = 0, plain least squares.
double robust_rho(double r, double huber_px);
double robust_weight(double r, double huber_px);

State initial_state(const Problem& problem, const Eigen::VectorXd& gamma);
Energy energy(const Problem& problem, const State& state);
// Projected landmarks of frame t minus the observed ones (2 × K).
Eigen::Matrix2Xd residuals(const Problem& problem, const State& state, int t);
// w_k · IRLS weight at the current residuals, per frame.
std::vector<Eigen::VectorXd> effective_weights(const Problem& problem, const State& state);

void fit_poses(const Problem& problem, State& state);  // §3.1.1
void interpolate_unobserved_poses(const Problem& problem, State& state);
// §3.1.2; returns how many landmarks changed vertex.
int update_contours(const Problem& problem, State& state);
void fit_identity(const Problem& problem, State& state);     // §3.1.3, Eq. 8-14
void fit_expressions(const Problem& problem, State& state);  // §3.1.4, Eq. 15-23

}  // namespace mien::fitting

namespace mien::fitting {

// Levenberg–Marquardt iterations over every unknown at once: all poses, all β_t and γ
// (contour correspondences held). The normal equations are block-banded over frames (the
// temporal terms couple β_t with β_t±1, β_t±2) with γ bordering every frame; they are
// solved by the banded block Cholesky and a Schur complement on γ, so the cost is linear
// in the number of frames. A step is taken only if it lowers the (robust) energy; the
// damping adapts across iterations, and the system's storage (tens of megabytes at
// T = 1,000) is kept from one iteration to the next.
class JointLevenbergMarquardt {
 public:
  // One iteration; false when no step lowering the energy was found. `settled`: the contour
  // correspondences did not change since the last step (the damping may then fall fast).
  // `current`: the state's energy on entry, and on return the state's after the step.
  bool step(const Problem& problem, State& state, bool settled, Energy& current);

 private:
  double damping_ = 1e-5;
  BlockBandedMatrix frames_{0, 0, 0};  // A: frame blocks (pose, free β) of JᵀJ + priors
  BlockBandedCholesky factor_;
  // B: frames × free γ, and L⁻¹ [B  a] (A = L Lᵀ): row-major, so that a frame's rows are
  // contiguous for the forward substitution with their I + 1 right-hand sides.
  BlockBandedCholesky::RowMajorMatrix border_;
  BlockBandedCholesky::RowMajorMatrix solved_;
  Eigen::VectorXd gradient_frames_;
  Eigen::MatrixXd identity_rows_;  // (V ×β β_t)ᵀ at the landmarks, for a batch of frames
  Eigen::MatrixXd expression_t_;  // (V ×γ γ)ᵀ at one frame's landmarks
  Eigen::MatrixXd jacobian_t_;    // one frame's Jacobian, transposed
};

}  // namespace mien::fitting
