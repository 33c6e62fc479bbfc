// `mien fit --landmarks shot.landmarks.json --model default --out shot.fit.json`: the joint
// fit of Algorithm 1 (or a baseline) with a Ceres-style summary.
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "fit_plot.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/stage/fit_stage.hpp"
#include "model_path.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien fit --landmarks TRACK.json --out FIT.json [--model default|FILE]\n"
    "                [--method joint|per_frame|first_frame_identity] [--sigma PX] [--iterations "
    "N]\n"
    "                [--lambda-identity X] [--lambda-expression X] [--lambda-velocity X] "
    "[--lambda-acceleration X]\n"
    "                [--landmark-bias PX] [--huber-sigmas X] [--contours visible|chain|fixed]\n"
    "                [--contour-settle N] [--smoothing default|auto] [--fps R]\n"
    "                [--plot ENERGIES.png] [--quiet]\n"
    "  --model    a .mienmodel file, or 'default' for $MIEN_CACHE/models/default.mienmodel\n"
    "  --sigma    the landmarks' noise in pixels (the λ's scale with σ²; default 1)\n"
    "  --landmark-bias  the landmarks' error that repeats in every frame, in pixels: the\n"
    "             identity prior counts it once per frame (default 0.5; 0: the prior\n"
    "             does not grow with the shot's length, right for synthetic shots only)\n"
    "  --contours how jaw landmarks find their vertex each iteration: among all jaw-line\n"
    "             vertices of their side (chain, default), among those facing the camera\n"
    "             (visible), or not at all, ICT's fixed vertices (fixed); see docs/fitting.md\n"
    "  --contour-settle  iterations after which the jaw landmarks keep their vertices (default\n"
    "             12; 0: re-matched in every iteration)\n"
    "  --smoothing the temporal λ's (velocity, acceleration): the defaults (default), or chosen\n"
    "             for this shot by held-out mouth landmarks (auto: a search of a few seconds, its\n"
    "             candidates on stderr, the choice in the sidecar); explicit --lambda-velocity or\n"
    "             --lambda-acceleration win over auto (no search)\n"
    "  --fps      the shot's frames per second, stated in the fit for the retime (default: the\n"
    "             track's frame_rate; none: unknown)\n";

FitMethod parse_method(const std::string& text) {
  if (text == "joint") return FitMethod::joint;
  if (text == "per_frame") return FitMethod::per_frame;
  if (text == "first_frame_identity") return FitMethod::first_frame_identity;
  throw Error({{}, {}, "--method"}, "must be joint, per_frame or first_frame_identity");
}

int run_fit(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args,
                    {"landmarks", "out", "model", "method", "sigma", "iterations",
                     "lambda-identity", "lambda-expression", "lambda-velocity",
                     "lambda-acceleration", "landmark-bias", "huber-sigmas", "contours",
                     "contour-settle", "smoothing", "plot", "fps"},
                    {"quiet"});
  const std::string landmarks_path = a.require("landmarks"), out = a.require("out");
  const std::optional<double> fps = frame_rate_option(a);
  // Every flag is checked before the model and the track are read.
  FitOptions options = default_fit_options(parse_method(a.get("method", "joint")));
  // The ranges as FitOptions::validate() states them, checked here so the flag is named.
  options.landmark_sigma_px = a.get_double("sigma", options.landmark_sigma_px, 1e-6, 1e6);
  options.max_iterations = a.get_int("iterations", options.max_iterations, 1, 100000);
  options.lambda_identity = a.get_double("lambda-identity", options.lambda_identity, 0, 1e12);
  options.lambda_expression = a.get_double("lambda-expression", options.lambda_expression, 0, 1e12);
  options.lambda_velocity = a.get_double("lambda-velocity", options.lambda_velocity, 0, 1e12);
  options.lambda_acceleration =
      a.get_double("lambda-acceleration", options.lambda_acceleration, 0, 1e12);
  options.landmark_bias_px = a.get_double("landmark-bias", options.landmark_bias_px, 0, 100);
  options.huber_sigmas = a.get_double("huber-sigmas", options.huber_sigmas, 0, 100);
  options.contour_settle_iterations =
      a.get_int("contour-settle", options.contour_settle_iterations, 0, 100000);
  if (a.has("contours")) options.contour_rule = parse_contour_rule(a.get("contours", ""), "--contours");
  SmoothingMode smoothing = parse_smoothing_mode(a.get("smoothing", "default"), "--smoothing");
  if (smoothing == SmoothingMode::automatic && options.method != FitMethod::joint)
    throw Error({{}, {}, "--smoothing"}, "auto chooses the joint fit's temporal λ's; --method " +
                                             std::string(fit_method_name(options.method)) + " has none to choose");
  if (smoothing == SmoothingMode::automatic && (a.has("lambda-velocity") || a.has("lambda-acceleration"))) {
    std::fprintf(stderr, "mien fit: --lambda-velocity/--lambda-acceleration given: they win over "
                         "--smoothing auto, no search\n");
    smoothing = SmoothingMode::given;
  }
  const std::string model_file = resolve_model_path(a.get("model", "default"));
  std::vector<std::string> outputs = {out};
  if (a.has("plot")) outputs.push_back(a.get("plot", ""));
  check_outputs({landmarks_path, model_file}, outputs);
  const auto shared_model = shared_face_model(model_file);  // read once per process
  const FaceModel& model = *shared_model;
  FitStageResult fit = fit_landmarks_file(model, model_file, landmarks_path, options, {}, smoothing);
  if (fit.smoothing) std::fputs(smoothing_report(*fit.smoothing).c_str(), stderr);
  if (fps) fit.sidecar.frame_rate = fps;  // overrides or supplies the track's
  write_fit_sidecar(out, fit.sidecar);

  std::cout << (a.has("quiet") ? fit.result.brief_report() + "\n" : fit.result.full_report());
  std::printf(
      "frames %d-%d: %d fitted, %d without landmarks (pose interpolated); reprojection RMS %.3f "
      "px\n",
      fit.sidecar.first_frame, fit.sidecar.last_frame, fit.summary.observed,
      fit.summary.interpolated, fit.summary.reprojection_rms_px);
  if (fit.sidecar.pixel_aspect != 1)
    std::printf("pixel aspect %g: fitted in square units, poses and RMS in the frame's pixels\n",
                fit.sidecar.pixel_aspect);
  if (fit.sidecar.frame_rate)
    std::printf("frame rate %s fps (%s)\n", format_frame_rate(*fit.sidecar.frame_rate).c_str(),
                fps ? "--fps" : "the track's");
  if (fit.result.termination == FitTermination::iteration_cap)
    std::printf("warning: the fit stopped at its cap of %d iterations before converging (last "
                "relative decrease %.2g, tolerance %.2g); the sidecar is usable, --iterations N "
                "lets it go further\n",
                options.max_iterations, fit.result.last_relative_decrease,
                options.relative_tolerance);
  std::printf("wrote %s\n", out.c_str());
  if (a.has("plot")) {
    write_fit_plot(a.get("plot", ""), fit.result);
    std::printf("wrote %s (expression trajectory and energies, the paper's Fig. 3)\n",
                a.get("plot", "").c_str());
  }
  return 0;
}

}  // namespace

Command fit_command() {
  return {"fit", "joint fit of identity, expressions and poses (Algorithm 1)", run_fit, kUsage};
}

}  // namespace mien::cli
