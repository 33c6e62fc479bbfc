// Prints the fit's figures on synthetic shots, every method at its own default λ's unless
// given: fit_quality [model noise outliers missing iterations λγ λβ λ1 λ2]
#include <cstdio>
#include <cstdlib>

#include "mien/fit/fit.hpp"
#include "mien/model/model_file.hpp"
#include "synthetic_shot.hpp"
#include "test_support.hpp"

using namespace mien;

int main(int argc, char** argv) {
  const FaceModel model =
      read_face_model(test::model_path(argc > 1 ? argv[1] : "default").string());
  test::SyntheticShotOptions so;
  so.noise_px = argc > 2 ? atof(argv[2]) : 1.0;
  so.outlier_fraction = argc > 3 ? atof(argv[3]) : 0.0;
  so.missing_fraction = argc > 4 ? atof(argv[4]) : 0.0;
  const auto shot = test::make_synthetic_shot(model, so);
  for (FitMethod m : {FitMethod::joint, FitMethod::per_frame, FitMethod::first_frame_identity}) {
    FitOptions o = default_fit_options(m);
    o.landmark_sigma_px = so.noise_px;
    o.max_iterations = argc > 5 ? atoi(argv[5]) : 20;
    if (argc > 6) o.lambda_identity = atof(argv[6]);
    if (argc > 7) o.lambda_expression = atof(argv[7]);
    if (argc > 8) o.lambda_velocity = atof(argv[8]);
    if (argc > 9) o.lambda_acceleration = atof(argv[9]);
    const FitResult r = fit_shot(model, shot.track, o);
    double lm = 0, beta = 0;
    int n = 0;
    std::vector<Eigen::VectorXd> b;
    for (size_t t = 0; t < r.frames.size(); ++t) {
      const Eigen::VectorXd g = m == FitMethod::per_frame
                                    ? r.frame_gammas[std::min(t, r.frame_gammas.size() - 1)]
                                    : r.gamma;
      const Eigen::Matrix2Xd p =
          project(r.frames[t].pose, model.vertices(r.frames[t].beta, g, shot.landmark_vertices));
      lm += (p - shot.clean[t]).squaredNorm();
      n += 68;
      beta += (r.frames[t].beta - shot.beta[t]).squaredNorm();
      b.push_back(r.frames[t].beta);
    }
    double id_al = 0, id_raw = 0;
    if (m == FitMethod::per_frame) {
      for (auto& g : r.frame_gammas)
        id_al += test::identity_error_mm(model, g, shot.gamma, true),
            id_raw += test::identity_error_mm(model, g, shot.gamma, false);
      id_al /= r.frame_gammas.size();
      id_raw /= r.frame_gammas.size();
    } else {
      id_al = test::identity_error_mm(model, r.gamma, shot.gamma, true);
      id_raw = test::identity_error_mm(model, r.gamma, shot.gamma, false);
    }
    bool mono = true;
    for (size_t i = 1; i < r.energies.size(); ++i)
      if (r.energies[i].total > r.energies[i - 1].total * (1 + 1e-12)) {
        mono = false;
        printf("  increase at %zu %s: %.9g -> %.9g\n", i, r.energies[i].step.c_str(),
               r.energies[i - 1].total, r.energies[i].total);
      }
    printf(
        "%-22s id aligned %.3f mm raw %.3f | landmarks %.3f px | beta rms %.4f | jitter %.4f "
        "(truth %.4f) | iters %d E %.6g mono %d | %s\n",
        fit_method_name(m), id_al, id_raw, std::sqrt(lm / n),
        std::sqrt(beta / (r.frames.size() * model.expression_modes())), test::jitter(b),
        test::jitter(shot.beta), r.iterations, r.energies.empty() ? 0.0 : r.energies.back().total,
        mono, r.stop_reason.c_str());
    double secs = 0;
    for (auto& [k, v] : r.step_seconds) secs += v;
    printf("   time %.2f s\n", secs);
  }
}
