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

#include "mien/base/progress.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"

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

// How contour landmarks (iBUG 0-16, the jaw line) find their vertex each iteration (§3.1.2).
enum class ContourRule {
  chain,    // among all jaw-line vertices of their side (the default, see FitOptions)
  visible,  // among those of the chain facing the camera in the frame's pose
  fixed,    // not at all: ICT's fixed jaw-line vertices
};
const char* contour_rule_name(ContourRule rule);
// "chain", "visible" or "fixed"; throws mien::Error naming `option` otherwise.
ContourRule parse_contour_rule(const std::string& text, const std::string& option);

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
  // σ_b: the part of each landmark's error, in pixels, that one subject repeats in every
  // frame (where the tracker puts a point against where the model has its vertex; weak
  // perspective of a face close to the camera), so that it does not average out over frames.
  // The identity prior is weighed λγ (σ² + T σ_b²) over T observed frames, not λγ σ²: the
  // landmarks of T frames tell γ no more than that error allows. Without it a real shot's
  // evidence for γ grew with T and the identity absorbed the error (franck's smile:
  // ‖γ − γ̄‖² = 1,343 where a real face has about 50; bulging brow and ears). docs/fitting.md.
  double landmark_bias_px = 0.5;
  LandmarkWeights weights;
  // Huber loss on each landmark's 2D residual, at huber_sigmas · σ; 0 for plain least squares.
  double huber_sigmas = 3.0;
  // The contour rule. `chain`, not `visible`: on real footage (franck 1-1000) matching only
  // vertices facing the camera predicted held-out jaw and mouth points worse than every chain
  // vertex competing (3.37 / 1.29 px against 2.96 / 1.15) and took 44 iterations against 31,
  // though it wins on the synthetic silhouette test (docs/fitting.md). In `visible` the
  // current vertex always competes, so that the step stays monotone.
  ContourRule contour_rule = ContourRule::chain;
  // After this many iterations the jaw landmarks keep their vertices (0: re-matched in every
  // iteration). On real shots some landmark re-matched in almost every iteration, each move
  // setting off further joint steps of 0.01 % each: franck's 4,998 frames took 64 iterations,
  // 300 frames 24-31, all past the cap of 20. Settled after 12 they converge in 15-17 (the
  // whole clip: 15) to an E within 0.2-0.3 % (cap12: 2.8 %), held-out jaw and mouth
  // unchanged to 0.3 % (docs/fitting.md, "Convergence on a long real shot").
  int contour_settle_iterations = 12;
  // Iterations of Algorithm 1 proper before the joint Levenberg–Marquardt refinement takes
  // over (each later iteration: contour re-matching, then one LM step in all unknowns).
  int coordinate_iterations = 1;
  int max_iterations = 20;
  // Stop when an iteration lowers E by less than this fraction. On real footage the last
  // iterations converge linearly (Huber reweighting; franck: each decrease ≈ 0.6× the one
  // before), so E then lies within about 1.5× this of its limit, far inside the 1e-4 asked.
  double relative_tolerance = 1e-6;

  // Throws mien::Error naming the option (its field name here) when one is out of range or
  // not finite: σ > 0; λ's, weights, σ_b and the Huber width ≥ 0 (Huber at most 100 σ,
  // σ_b at most 100 px); at least one iteration.
  // fit_shot calls it; a CLI or node may call it before reading any file.
  void validate() const;
};

// The λ's found best for each method by the search documented in docs/fitting.md (synthetic
// shots from the exact ICT model, σ = 1 px): the joint fit's, and each baseline's own, so
// that the baselines are compared at their best.
FitOptions default_fit_options(FitMethod method);

// Why the descent stopped. A node warns on `iteration_cap` (the fit may still be improving:
// FitResult::last_relative_decrease says how far from converged), `cancelled` results are not
// meant to be written.
enum class FitTermination {
  converged,      // no Levenberg-Marquardt step lowers the energy any more
  tolerance,      // an iteration lowered E by less than relative_tolerance
  iteration_cap,  // max_iterations reached first
  cancelled,      // the progress callback asked to stop
  per_frame,      // the per-frame baseline: each frame stopped on its own
};
const char* fit_termination_name(FitTermination termination);
// Whether the fit a sidecar holds stopped at its iteration cap (its `termination` names
// FitTermination::iteration_cap); false for sidecars older than the record.
bool stopped_at_iteration_cap(const FitSidecar& fit);

// The fit's progress (mien/base/progress.hpp): iterations done of the cap, and the energy
// now. Cancelled, the fit stops after the current iteration, with the state reached so far.

struct FitResult {
  FitMethod method = FitMethod::joint;
  Eigen::VectorXd gamma;  // the shot's identity (per_frame: frame 0's, see below)
  std::vector<Eigen::VectorXd> frame_gammas;        // per_frame only: each frame's own identity
  std::vector<FitFrame> frames;                     // one per frame of the track's range
  std::vector<std::vector<int>> landmark_vertices;  // per frame, the vertex of each landmark
  std::vector<EnergyRecord> energies;  // after every step of every iteration (joint part)
  std::map<std::string, double> step_seconds;
  int iterations = 0;
  FitTermination termination = FitTermination::tolerance;
  double last_relative_decrease = 0;  // of the last iteration (joint and first-frame fits)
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
// options.validate() is called first. `progress` is called after every iteration of the
// joint and first-frame fits, and after every frame of the per-frame baseline (iteration =
// frames done of the frames).
// A track of non-square pixels (track.pixel_aspect ≠ 1) is fitted in square units (x times
// the aspect: the weak-perspective camera is square, and a face is not squeezed by the
// pixels it is filmed in); the poses returned carry the aspect (Pose::pixel_aspect), so they
// project to the frame's pixels, and residual_px is in the frame's pixels too.
FitResult fit_shot(const FaceModel& model, const LandmarkTrack& track,
                   const FitOptions& options = {}, const Progress& progress = {});

// The joint fit started from `start` (an earlier joint fit of the same track range: its γ,
// β_t, poses and landmark vertices) instead of the mean face: what a search over the λ's
// (fit_smoothing.hpp) uses to fit each candidate from its neighbour's solution in a few
// iterations. options.coordinate_iterations rounds of Algorithm 1 come first, as in fit_shot
// (0 goes straight to the joint step). Throws mien::Error when the method is not joint or
// `start` covers another frame range.
FitResult fit_shot_from(const FaceModel& model, const LandmarkTrack& track,
                        const FitOptions& options, const FitResult& start,
                        const Progress& progress = {});

// The sidecar record of a fit (model and landmark provenance filled by the caller).
FitSidecar to_sidecar(const FitResult& result, const FaceModel& model, const LandmarkTrack& track,
                      const FitOptions& options);

}  // namespace mien
