#include "synthetic_shot.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <random>

namespace mien::test {
SyntheticShot make_synthetic_shot(const FaceModel& model, const SyntheticShotOptions& options) {
  std::mt19937 random(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SyntheticShot shot;
  // The mean identity plus N(0, 1) on every coordinate but the gauge γ0 = 1 (both layouts).
  shot.gamma = model.mean_identity();
  for (Eigen::Index i = 1; i < shot.gamma.size(); ++i) shot.gamma(i) += normal(random);
  shot.landmark_vertices = model.landmarks_ibug68();

  const int T = options.frames;
  shot.track.point_count = 68;
  shot.track.image_width = 1280;
  shot.track.image_height = 720;
  shot.track.source = "synthetic";
  for (int t = 0; t < T; ++t) {
    const double u = static_cast<double>(t) / (T - 1);
    const double smile = std::pow(std::sin(M_PI * options.smile_cycles * u), 2);  // 0 -> 1 -> 0
    shot.beta.push_back(model.mix_expressions({{"mouthSmile_L", 0.8 * smile},
                                               {"mouthSmile_R", 0.8 * smile},
                                               {"cheekSquint_L", 0.4 * smile},
                                               {"cheekSquint_R", 0.4 * smile},
                                               {"jawOpen", 0.3 * smile}}));
    Pose pose;
    pose.yaw_degrees = 35 * std::sin(2 * M_PI * u);
    pose.pitch_degrees = 10 * std::sin(2 * M_PI * 1.5 * u + 0.5);
    pose.roll_degrees = 15 * std::sin(2 * M_PI * 0.75 * u + 1.0);
    pose.scale = 20.0;  // px per cm: ICT's face is about 15 cm wide
    pose.translation = {640 + 40 * std::sin(2 * M_PI * u), 360 + 20 * std::cos(2 * M_PI * u)};
    shot.pose.push_back(pose);
    shot.clean.push_back(
        project(pose, model.vertices(shot.beta[t], shot.gamma, shot.landmark_vertices)));
  }
  for (int t = 0; t < T; ++t) {
    if (unit(random) < options.missing_fraction) continue;
    LandmarkFrame frame;
    frame.frame = t + 1;
    frame.points = shot.clean[t];
    for (Eigen::Index k = 0; k < frame.points.cols(); ++k) {
      frame.points.col(k) += options.noise_px * Eigen::Vector2d(normal(random), normal(random));
      if (unit(random) < options.outlier_fraction) {
        const double angle = 2 * M_PI * unit(random), distance = 10 + 20 * unit(random);
        frame.points.col(k) += distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      }
    }
    shot.track.frames.push_back(frame);
  }
  return shot;
}

double identity_error_mm(const FaceModel& model, const Eigen::VectorXd& gamma,
                         const Eigen::VectorXd& truth, bool align) {
  return shape_error_mm(model.shape(model.neutral_expression(), gamma),
                        model.shape(model.neutral_expression(), truth), align);
}

double shape_error_mm(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, bool align) {
  Eigen::Matrix3Xd moved = a;
  if (align) {  // Umeyama: the similarity taking a onto b in the least-squares sense
    const Eigen::Matrix4d t = Eigen::umeyama(a, b, true);
    moved = (t.topLeftCorner<3, 3>() * a).colwise() + t.topRightCorner<3, 1>();
  }
  return 10.0 * std::sqrt((moved - b).colwise().squaredNorm().mean());
}

double jitter(const std::vector<Eigen::VectorXd>& beta) {
  double sum = 0;
  for (size_t t = 1; t + 1 < beta.size(); ++t)
    sum += (beta[t + 1] - 2 * beta[t] + beta[t - 1]).norm();
  return beta.size() > 2 ? sum / (beta.size() - 2) : 0;
}

}  // namespace mien::test
