// A synthetic shot made from a face model with known identity, expressions and poses: the
// ground truth of the fitting tests and benchmarks.
//
// T frames; γ random; β goes neutral -> strong smile (mouthSmile ≈ 0.8, cheekSquint ≈ 0.4,
// jawOpen ≈ 0.3) -> neutral (smile_cycles times); yaw sweeps ±35°, pitch ±10°, roll ±15°;
// the face is about 300 px wide. Landmarks are the model's iBUG-68 vertices projected (the
// jaw points are ICT's jawline vertices, on the contour chains), plus Gaussian noise; options
// drop frames or move points far away (outliers).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/model/face_model.hpp"
#include "mien/model/pose.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien::test {

struct SyntheticShotOptions {
  int frames = 120;
  double noise_px = 1.0;
  double missing_fraction = 0.0;  // whole frames without landmarks
  double outlier_fraction = 0.0;  // points moved 10-30 px
  unsigned seed = 1;
  // Smiles over the shot: 1 is the slow smile above; more make the truth's expressions fast
  // (15 in 120 frames: one every 8 frames, speech-like at 25 fps), what the temporal λ's
  // must follow rather than smooth away.
  double smile_cycles = 1;
};

struct SyntheticShot {
  Eigen::VectorXd gamma;
  std::vector<Eigen::VectorXd> beta;
  std::vector<Pose> pose;
  std::vector<int> landmark_vertices;   // the 68 vertices the landmarks come from
  std::vector<Eigen::Matrix2Xd> clean;  // noise-free landmarks per frame
  LandmarkTrack track;                  // what the fitter sees (frames numbered from 1)
};

SyntheticShot make_synthetic_shot(const FaceModel& model, const SyntheticShotOptions& options = {});

// RMS over vertices (mm) between the neutral shapes of two identities, after the best
// similarity transform (the unobservable gauge of weak perspective) or raw.
double identity_error_mm(const FaceModel& model, const Eigen::VectorXd& gamma,
                         const Eigen::VectorXd& truth, bool align);
// The same for two shapes on one mesh (e.g. from two models of the same topology).
double shape_error_mm(const Eigen::Matrix3Xd& shape, const Eigen::Matrix3Xd& truth, bool align);

// Mean ‖β_{t+1} − 2β_t + β_{t−1}‖ over a trajectory.
double jitter(const std::vector<Eigen::VectorXd>& beta);

}  // namespace mien::test
