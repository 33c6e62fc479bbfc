#include "mien/fit/fit_option_table.hpp"

#include "sidecar/options_record.hpp"

namespace mien {
namespace {

using Description = OptionDescription<FitOptions>;

// A landmark group's weight (W of Eq. 3): recorded, not offered (docs/fitting.md says why
// these values).
Description weight_option(const char* name, const char* help, double LandmarkWeights::*field) {
  Description d = described<FitOptions>(name, "", "", "", help);
  d.kind = OptionKind::real;
  d.low = d.display_low = 0, d.high = d.display_high = 1e6;
  d.get = [field](const FitOptions& o) { return o.weights.*field; };
  d.set = [field](FitOptions& o, double v) { o.weights.*field = v; };
  return d.offered(kRecordedOnly);
}

OptionTable<FitOptions> make_table() {
  using O = FitOptions;
  // 1e12: beyond any λ that keeps the data term meaningful.
  return {
      choice_option<O>("method", "method", "Method",
                       "the paper's joint fit, or a baseline of §5.5: each frame alone "
                       "(per_frame) or the first frame's identity kept (first_frame_identity)",
                       &O::method,
                       {FitMethod::joint, FitMethod::per_frame, FitMethod::first_frame_identity},
                       fit_method_name)
          .offered(kOnCommandLine),  // the node runs the paper's fit
      real_option<O>("landmark_sigma_px", "sigma", "Landmark noise (px)", "px",
                     "the landmarks' noise; the λ's scale with its square", &O::landmark_sigma_px,
                     1e-6, 1e6, 0.1, 10)
          .known_in_node_as("sigma"),
      real_option<O>("lambda_identity", "lambda-identity", "λ identity", "",
                     "prior on the identity (λγ of Eq. 7)", &O::lambda_identity, 0, 1e12, 0, 10),
      real_option<O>("lambda_expression", "lambda-expression", "λ expression", "",
                     "prior on each expression (λβ of Eq. 7)", &O::lambda_expression, 0, 1e12, 0,
                     100),
      real_option<O>("lambda_velocity", "lambda-velocity", "λ velocity", "",
                     "smoothness of the expressions in time, first differences (λ1); chosen "
                     "for the shot when smoothing is auto",
                     &O::lambda_velocity, 0, 1e12, 0, 1e4),
      real_option<O>("lambda_acceleration", "lambda-acceleration", "λ acceleration", "",
                     "smoothness in time, second differences (λ2); lower both for fast speech; "
                     "chosen for the shot when smoothing is auto",
                     &O::lambda_acceleration, 0, 1e12, 0, 1e7),
      real_option<O>("landmark_bias_px", "landmark-bias", "Systematic error (px)", "px",
                     "the landmarks' error that repeats in every frame: the identity prior "
                     "counts it once per frame, so that a long shot's identity stays a "
                     "plausible face (0: for synthetic shots only)",
                     &O::landmark_bias_px, 0, 100, 0, 5),
      real_option<O>("huber_sigmas", "huber-sigmas", "Robust width (σ)", "x noise",
                     "the Huber loss's width in units of the landmarks' noise; 0: least squares",
                     &O::huber_sigmas, 0, 100, 0, 10),
      choice_option<O>("contours", "contours", "Jaw-line matching",
                       "how jaw landmarks find their vertex each iteration: among the whole jaw "
                       "chain of their side (chain), only vertices facing the camera (visible), "
                       "or ICT's fixed vertices (fixed); docs/fitting.md",
                       &O::contour_rule,
                       {ContourRule::chain, ContourRule::visible, ContourRule::fixed},
                       contour_rule_name),
      integer_option<O>("contour_settle_iterations", "contour-settle", "Settle jaw after", "",
                        "iterations after which the jaw landmarks keep their vertices (0: "
                        "re-matched in every iteration)",
                        &O::contour_settle_iterations, 0, 100000),
      integer_option<O>("max_iterations", "iterations", "Iterations", "", "the fit's iteration cap",
                        &O::max_iterations, 1, 100000)
          .known_in_node_as("iterations"),
      // validate() also asks for at most max_iterations.
      integer_option<O>("coordinate_iterations", "", "", "",
                        "iterations of Algorithm 1 proper before the joint Levenberg-Marquardt "
                        "refinement takes over",
                        &O::coordinate_iterations, 0, 100000)
          .offered(kRecordedOnly),
      real_option<O>("relative_tolerance", "", "", "",
                     "stop when an iteration lowers the energy by less than this fraction",
                     &O::relative_tolerance, 0, 1, 0, 1)
          .offered(kRecordedOnly),
      weight_option("weights.brows", "weight of the brow landmarks (iBUG 17-26)",
                    &LandmarkWeights::brows),
      weight_option("weights.contour", "weight of the jaw-line landmarks (iBUG 0-16)",
                    &LandmarkWeights::contour),
      weight_option("weights.other", "weight of the eye, nose and mouth landmarks",
                    &LandmarkWeights::other),
  };
}

}  // namespace

const OptionTable<FitOptions>& fit_option_table() {
  static const OptionTable<FitOptions> table = make_table();
  return table;
}

nlohmann::json fit_options_record(const FitOptions& options) {
  return options_record(fit_option_table(), options);
}

FitOptions recorded_fit_options(const FitSidecar& fit, const std::string& fit_path) {
  const json_fields::Fields fields(fit_path);
  const OptionTable<FitOptions>& table = fit_option_table();
  // The method first: the other options' defaults are the method's.
  const OptionTable<FitOptions> method_only = {*find_option(table, "method")};
  const FitOptions method = options_from_record(method_only, fit.options, fields, FitOptions{});
  const FitOptions options =
      options_from_record(table, fit.options, fields, default_fit_options(method.method));
  if (options.coordinate_iterations > options.max_iterations)  // as validate() asks
    fields.fail("options.coordinate_iterations", "is more than options.max_iterations");
  return options;
}

}  // namespace mien
