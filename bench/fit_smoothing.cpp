// `--smoothing auto` against the defaults on a real track (figures, and the time ratio of the
// two fits measured in the same run): the λ's chosen, the held-out mouth RMS of each fitted to
// convergence (tests/support/held_out.hpp, independent of the search), β jitter, and how well the
// fitted jawOpen follows the tracked inner-lip gap (Pearson correlation over the observed
// frames; the gap is the mean distance of the inner lips' middle points 61-63 to 67-65, over
// the outer eye corners' distance so that a face moving nearer does not open its mouth).
//
// usage: fit_smoothing MODEL TRACK.json
#include <cmath>
#include <cstdio>
#include <ctime>

#include "held_out.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/model/model_file.hpp"
#include "mien/stage/fit_stage.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

using namespace mien;

namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i)
    ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
  return ab / std::sqrt(aa * bb);
}

// Pearson r of jawOpen's strength in `fit` with the track's inner-lip gap (68-point tracks).
double jaw_gap_correlation(const FaceModel& model, const LandmarkTrack& track, const FitResult& fit) {
  if (track.point_count != 68) return NAN;
  std::vector<double> jaw, gap;
  for (const LandmarkFrame& record : track.frames) {
    if (record.points.cols() != 68) continue;
    const auto& p = record.points;
    const double eyes = (p.col(36) - p.col(45)).norm();
    const double opening =
        ((p.col(61) - p.col(67)).norm() + (p.col(62) - p.col(66)).norm() + (p.col(63) - p.col(65)).norm()) / 3;
    gap.push_back(opening / eyes);
    jaw.push_back(expression_strength(
        model, fit.frames[static_cast<size_t>(record.frame - fit.frames.front().frame)].beta, {"jawOpen"}));
  }
  return correlation(jaw, gap);
}

std::vector<Eigen::VectorXd> betas(const FitResult& fit) {
  std::vector<Eigen::VectorXd> out;
  for (const FitFrame& f : fit.frames) out.push_back(f.beta);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fit_smoothing MODEL TRACK.json\n");
    return 2;
  }
  const FaceModel model = read_face_model(test::model_path(argv[1]).string());
  const std::string track_path = argv[2];
  const LandmarkTrack track = read_landmark_track(track_path);
  const FitOptions defaults = default_fit_options(FitMethod::joint);

  // Processor time, not wall time: the fit runs on one core, and on a shared machine the
  // wall clock counts the other jobs too.
  const std::clock_t t0 = std::clock();
  const FitStageResult plain = fit_landmarks_file(model, argv[1], track_path, defaults);
  const std::clock_t t1 = std::clock();
  const FitStageResult automatic =
      fit_landmarks_file(model, argv[1], track_path, defaults, {}, SmoothingMode::automatic);
  const std::clock_t t2 = std::clock();
  const double plain_s = static_cast<double>(t1 - t0) / CLOCKS_PER_SEC;
  const double auto_s = static_cast<double>(t2 - t1) / CLOCKS_PER_SEC;
  std::fputs(smoothing_report(*automatic.smoothing).c_str(), stdout);

  FitOptions chosen = defaults;
  chosen.lambda_velocity = automatic.smoothing->lambda_velocity;
  chosen.lambda_acceleration = automatic.smoothing->lambda_acceleration;
  // Held out to convergence (not the fit's default cap): the λ's compared, not the stop.
  FitOptions converged_defaults = defaults, converged_chosen = chosen;
  converged_defaults.max_iterations = converged_chosen.max_iterations = 100;
  const test::HeldOut held_default = test::held_out_mouth_error(model, track, converged_defaults);
  const test::HeldOut held_chosen = test::held_out_mouth_error(model, track, converged_chosen);

  std::printf("%s: %zu frames\n", track_path.c_str(), plain.result.frames.size());
  std::printf("%-8s %-22s %-16s %-10s %-12s %s\n", "", "lambda-v, lambda-a", "held-out mouth", "jitter",
              "jaw~lip gap", "fit (iterations, CPU s)");
  std::printf("%-8s %-9g %-12g %-7.4f px %-10.4f %-12.3f %d, %.2f s\n", "default", defaults.lambda_velocity,
              defaults.lambda_acceleration, held_default.rms_px, test::jitter(betas(plain.result)),
              jaw_gap_correlation(model, track, plain.result), plain.result.iterations, plain_s);
  std::printf("%-8s %-9g %-12g %-7.4f px %-10.4f %-12.3f %d, %.2f s (search %.2f s wall)\n", "auto",
              chosen.lambda_velocity, chosen.lambda_acceleration, held_chosen.rms_px,
              test::jitter(betas(automatic.result)), jaw_gap_correlation(model, track, automatic.result),
              automatic.result.iterations, auto_s, automatic.smoothing->seconds);
  std::printf("processor time auto / default: %.2f (same run)\n", auto_s / plain_s);
}
