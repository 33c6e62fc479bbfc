// The joint fit of the paper's Algorithm 1 (§3): one identity γ for the whole shot, per
// frame an expression β_t and a weak-perspective pose, minimising
//     E = E_f + λγ E_γ + λβ E_β + E_e                                          (Eq. 7)
// by coordinate descent: pose per frame (§3.1.1), contour correspondences (§3.1.2),
// identity (§3.1.3, Eq. 8-14), all expressions at once (§3.1.4, Eq. 15-23). Every step
// lowers E or leaves it, robust loss included (iteratively reweighted least squares is a
// majorise-minimise step for the Huber loss).
//
// Options in (FitOptions), result out (FitResult) with the energy after every step of every
// iteration (the paper's Fig. 3), step timings and the reason the descent stopped.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"
#include "mien/landmark_track.hpp"

namespace mien {

enum class FitMethod {
  joint,      // the paper: one γ from all frames, temporally smooth β
  per_frame,  // baseline of §5.5, the single-image fit of [22]: each frame alone, own γ, no
              // temporal terms
  first_frame_identity,  // baseline of §5.5, Dale et al. [5]: γ from the first frame only, then
                         // fixed
};
const char* fit_method_name(FitMethod method);

// Landmark weights of §3 (W of Eq. 3), by iBUG group.
struct LandmarkWeights {
  double brows = 0.5;    // 17-26: hard to place on a textureless model
  double contour = 1.0;  // 0-16: the jaw line, matched to the silhouette
  double other = 2.0;    // eyes, nose, mouth
};

struct FitOptions {
  FitMethod method = FitMethod::joint;
  // λ's of Eq. 7, for landmarks with 1 px noise; the fit multiplies them by σ² (a Gaussian
  // landmark likelihood 1/(2σ²)‖r‖² against unit-Gaussian priors), so they keep their
  // meaning at any noise level.
  double lambda_identity = 1.0;      // λγ
  double lambda_expression = 1.0;    // λβ
  double lambda_velocity = 1000.0;   // λ1 (first differences of β)
  double lambda_acceleration = 1e6;  // λ2 (second differences of β)
  double landmark_sigma_px = 1.0;    // σ: the landmarks' noise, in pixels
  LandmarkWeights weights;
  // Huber loss on each landmark's 2D residual, at huber_sigmas · σ; 0 for plain least squares.
  double huber_sigmas = 3.0;
  bool update_contours = true;  // §3.1.2; off keeps ICT's fixed jaw-line vertices
  // Re-match contour landmarks only to chain vertices facing the camera in the frame's pose
  // (the visible side of the silhouette when the head turns); the current vertex always
  // competes, so that the step stays monotone. Off by default: on real footage (franck
  // 1-1000) it predicted held-out jaw and mouth points worse than every chain vertex
  // competing (3.37 / 1.29 px against 2.96 / 1.15) and took 44 iterations against 31,
  // though it wins on the synthetic silhouette test (docs/fitting.md).
  bool contour_visible_only = false;
  // Iterations of Algorithm 1 proper before the joint Levenberg–Marquardt refinement takes
  // over (each later iteration: contour re-matching, then one LM step in all unknowns).
  int coordinate_iterations = 1;
  int max_iterations = 20;
  // Stop when an iteration lowers E by less than this fraction. On real footage the last
  // iterations converge linearly (Huber reweighting; franck: each decrease ≈ 0.6× the one
  // before), so E then lies within about 1.5× this of its limit, far inside the 1e-4 asked.
  double relative_tolerance = 1e-6;
};

// The λ's found best for each method by the search documented in docs/fitting.md (synthetic
// shots from the exact ICT model, σ = 1 px): the joint fit's, and each baseline's own, so
// that the baselines are compared at their best.
FitOptions default_fit_options(FitMethod method);

struct FitResult {
  FitMethod method = FitMethod::joint;
  Eigen::VectorXd gamma;  // the shot's identity (per_frame: frame 0's, see below)
  std::vector<Eigen::VectorXd> frame_gammas;        // per_frame only: each frame's own identity
  std::vector<FitFrame> frames;                     // one per frame of the track's range
  std::vector<std::vector<int>> landmark_vertices;  // per frame, the vertex of each landmark
  std::vector<EnergyRecord> energies;  // after every step of every iteration (joint part)
  std::map<std::string, double> step_seconds;
  int iterations = 0;
  std::string stop_reason;

  // "12 iterations, E 1523.4 -> 201.7, stopped: relative decrease 3e-08 < 1e-07"
  std::string brief_report() const;
  // Per iteration and step: energies and time (Ceres' FullReport in spirit).
  std::string full_report() const;
};

// Fits the frames from the track's first to its last frame; frames missing from the track,
// lost frames and points of confidence 0 carry no weight, and the temporal terms fill them
// in (the pose of a frame without landmarks is interpolated and flagged). Deterministic.
// Throws mien::Error when the track has fewer than one frame with landmarks, or a run of
// more than 1000 frames without landmarks (docs/reliability.md, "Gaps in a track").
FitResult fit_shot(const FaceModel& model, const LandmarkTrack& track,
                   const FitOptions& options = {});

// The sidecar record of a fit (model and landmark provenance filled by the caller).
FitSidecar to_sidecar(const FitResult& result, const FaceModel& model, const LandmarkTrack& track,
                      const FitOptions& options);

}  // namespace mien
