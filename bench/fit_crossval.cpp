// Cross-validation of the fit's λ's on a real track (figures, not timings): the mouth points
// (iBUG 48-67) of every k-th frame are held out (confidence 0), the shot is fitted, and the
// held-out points are predicted from the fitted pose, identity and expression of that frame.
// Too much temporal smoothing cannot follow speech; too little lets β chase the tracker's
// noise. Reported: held-out mouth RMS, kept interior and mouth RMS, β jitter.
//
// usage: fit_crossval MODEL TRACK.json [k=5] [λγ λβ λ1 λ2] [iterations] [mouth|jaw]
//        [visible|chain|fixed] [σ_b px] [contour settle] [GRADE.json]  (λ's for σ = 1;
//        default the joint fit's)
// GRADE.json: the held-out points are graded against this track's points instead of TRACK's
// (same frames): a track refined by the fit (mien track --refine-with) is fitted, and graded
// against the original, so that it is not graded against its own output.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mien/fit/fit.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/model_file.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

using namespace mien;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: fit_crossval MODEL TRACK.json [k] [λγ λβ λ1 λ2] [iterations] [mouth|jaw] "
                 "[visible|chain|fixed] [σ_b px] [contour settle] [GRADE.json]\n");
    return 2;
  }
  const FaceModel model = read_face_model(test::model_path(argv[1]).string());
  const LandmarkTrack track = read_landmark_track(argv[2]);
  const int k = argc > 3 ? std::atoi(argv[3]) : 5;
  FitOptions options = default_fit_options(FitMethod::joint);
  if (argc > 4) options.lambda_identity = std::atof(argv[4]);
  if (argc > 5) options.lambda_expression = std::atof(argv[5]);
  if (argc > 6) options.lambda_velocity = std::atof(argv[6]);
  if (argc > 7) options.lambda_acceleration = std::atof(argv[7]);
  if (argc > 8) options.max_iterations = std::atoi(argv[8]);
  // Which points are held out: the mouth (tests the temporal λ's) or the jaw line (tests the
  // contour rule). A held-out jaw point is predicted from the vertex its landmark had in the
  // frame before (the fit could not match it in its own frame), so every rule is judged alike.
  const bool jaw = argc > 9 && std::string(argv[9]) == "jaw";
  if (argc > 10) options.contour_rule = parse_contour_rule(argv[10], "contour rule (argument 10)");
  if (argc > 11) options.landmark_bias_px = std::atof(argv[11]);
  if (argc > 12) options.contour_settle_iterations = std::atoi(argv[12]);
  const std::string contours = contour_rule_name(options.contour_rule);
  const LandmarkTrack grade = argc > 13 ? read_landmark_track(argv[13]) : track;
  if (grade.frames.size() != track.frames.size()) {
    std::fprintf(stderr, "%s has %zu frames, %s %zu: not the same shot\n", argv[13],
                 grade.frames.size(), argv[2], track.frames.size());
    return 1;
  }
  for (size_t i = 0; i < grade.frames.size(); ++i)
    if (grade.frames[i].frame != track.frames[i].frame ||
        grade.frames[i].points.cols() != track.frames[i].points.cols()) {
      std::fprintf(stderr, "frame %d: %s and %s differ in frames or points\n",
                   track.frames[i].frame, argv[13], argv[2]);
      return 1;
    }

  auto held_out = [&](size_t index, int point) {
    return index % static_cast<size_t>(k) == static_cast<size_t>(k / 2) &&
           (jaw ? mien::ibug68::kJaw.contains(point) : mien::ibug68::kMouth.contains(point));
  };
  LandmarkTrack training = track;
  for (size_t i = 0; i < training.frames.size(); ++i) {
    LandmarkFrame& frame = training.frames[i];
    if (frame.points.cols() == 0) continue;
    Eigen::VectorXd confidence =
        frame.confidence.value_or(Eigen::VectorXd::Ones(frame.points.cols()));
    for (int p = 0; p < frame.points.cols(); ++p)
      if (held_out(i, p)) confidence(p) = 0;
    frame.confidence = confidence;
  }
  const FitResult result = fit_shot(model, training, options);

  double held_sum = 0, kept_sum = 0, mouth_sum = 0;
  int held_count = 0, kept_count = 0, mouth_count = 0;
  std::vector<Eigen::VectorXd> betas;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const LandmarkFrame& frame = grade.frames[i];
    const size_t t = static_cast<size_t>(frame.frame - track.frames.front().frame);
    betas.push_back(result.frames[t].beta);
    if (frame.points.cols() == 0) continue;
    std::vector<int> vertices = result.landmark_vertices[t];
    if (jaw && t > 0)
      for (int p = mien::ibug68::kJaw.first; p <= mien::ibug68::kJaw.last && p < static_cast<int>(vertices.size()); ++p)
        vertices[p] = result.landmark_vertices[t - 1][p];
    const Eigen::Matrix2Xd predicted = project(
        result.frames[t].pose, model.vertices(result.frames[t].beta, result.gamma, vertices));
    for (int p = 0; p < frame.points.cols(); ++p) {
      const double squared = (predicted.col(p) - frame.points.col(p)).squaredNorm();
      if (held_out(i, p)) {
        held_sum += squared, ++held_count;
      } else if (p >= 17) {  // interior points: the contour's correspondence moves
        kept_sum += squared, ++kept_count;
        if (mien::ibug68::kMouth.contains(p)) mouth_sum += squared, ++mouth_count;
      }
    }
  }
  std::printf(
      "lambda %g %g %g %g | %s, contours %s | held-out %.3f px | kept interior %.3f px, mouth %.3f "
      "px | jitter "
      "%.4f | %d "
      "iterations, %s%s%s\n",
      options.lambda_identity, options.lambda_expression, options.lambda_velocity,
      options.lambda_acceleration, jaw ? "jaw" : "mouth", contours.c_str(),
      std::sqrt(held_sum / std::max(1, held_count)), std::sqrt(kept_sum / std::max(1, kept_count)),
      std::sqrt(mouth_sum / std::max(1, mouth_count)), test::jitter(betas), result.iterations,
      result.stop_reason.c_str(), argc > 13 ? " | graded against " : "", argc > 13 ? argv[13] : "");
}
