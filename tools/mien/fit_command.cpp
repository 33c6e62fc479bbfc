// `mien fit --landmarks shot.landmarks.json --model default --out shot.fit.json`: the joint
// fit of Algorithm 1 (or a baseline) with a Ceres-style summary.
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "fit_plot.hpp"
#include "mien/base/error.hpp"
#include "mien/fit/fit_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/stage/fit_stage.hpp"
#include "model_path.hpp"
#include "option_flags.hpp"
#include "pipeline_jobs.hpp"

namespace mien::cli {
namespace {

// The options' flags and help lines come from fit_option_table().
const std::string& usage() {
  static const std::string text =
      "usage: mien fit --landmarks TRACK.json --out FIT.json [--model default|FILE]\n"
      "                [--smoothing default|auto] [--fps R] [--plot ENERGIES.png] [--quiet]\n"
      "                " +
      wrap_words(option_flag_synopsis(fit_option_table()), 16, 16) +
      "\n"
      "  --model      a .mienmodel file, or 'default' for $MIEN_CACHE/models/default.mienmodel\n"
      "  --smoothing  the temporal λ's (velocity, acceleration): the defaults (default), or "
      "chosen\n"
      "               for this shot by held-out mouth landmarks (auto: a search of a few seconds,\n"
      "               its candidates on stderr, the choice in the sidecar); auto cannot be given\n"
      "               with --lambda-velocity or --lambda-acceleration\n"
      "  --fps        the shot's frames per second, stated in the fit for the retime (default: "
      "the\n"
      "               track's frame_rate; none: unknown)\n" +
      option_flag_help(fit_option_table()) +
      "  The λ's are the joint fit's defaults; the baselines (--method) have their own.\n";
  return text;
}

// The options as the flags give them, over the defaults of the method the flags name.
FitOptions read_fit_options(const Arguments& a) {
  const OptionTable<FitOptions>& table = fit_option_table();
  FitOptions method;
  read_option_flags(a, {*find_option(table, "method")}, method);
  FitOptions options = default_fit_options(method.method);
  read_option_flags(a, table, options);
  return options;
}

FitJob parse_fit(const std::vector<std::string>& args) {
  const Arguments a(args,
                    with_option_flags({"landmarks", "out", "model", "smoothing", "plot", "fps"},
                                      fit_option_table()),
                    {"quiet"});
  FitJob job;
  job.landmarks = a.require("landmarks");
  job.out = a.require("out");
  job.fps = frame_rate_option(a);
  // Every flag is checked before the model and the track are read.
  job.options = read_fit_options(a);
  job.smoothing = parse_smoothing_mode(a.get("smoothing", "default"), "--smoothing");
  if (job.smoothing == SmoothingMode::automatic && job.options.method != FitMethod::joint)
    throw Error({{}, {}, "--smoothing"}, "auto chooses the joint fit's temporal λ's; --method " +
                                             std::string(fit_method_name(job.options.method)) +
                                             " has none to choose");
  // One rule in both front ends: auto chooses λ1 and λ2 around the defaults (the Fit Face
  // node disables its two parameters), so a value given for either would not be the one used.
  for (const char* flag : {"lambda-velocity", "lambda-acceleration"})
    if (job.smoothing == SmoothingMode::automatic && a.has(flag))
      throw Error({{}, {}, std::string("--") + flag},
                  "cannot be given with --smoothing auto, which chooses it for the shot; give "
                  "one or the other");
  job.model = a.get("model", "default");
  if (a.has("plot")) job.plot = a.get("plot", "");
  job.quiet = a.has("quiet");
  return job;
}

int run_fit(const std::vector<std::string>& args) {
  run_fit_job(parse_fit(args));
  return 0;
}

}  // namespace

void run_fit_job(const FitJob& job) {
  const FitOptions& options = job.options;
  const std::string model_file = resolve_model_path(job.model);
  std::vector<std::string> outputs = {job.out};
  if (job.plot) outputs.push_back(*job.plot);
  check_outputs({job.landmarks, model_file}, outputs);
  const auto shared_model = shared_face_model(model_file);  // read once per process
  const FaceModel& model = *shared_model;
  FitStageResult fit =
      fit_landmarks_file(model, model_file, job.landmarks, options, {}, job.smoothing);
  if (fit.smoothing) std::fputs(smoothing_report(*fit.smoothing).c_str(), stderr);
  if (job.fps) fit.sidecar.frame_rate = job.fps;  // overrides or supplies the track's
  write_fit_sidecar(job.out, fit.sidecar);

  std::cout << (job.quiet ? fit.result.brief_report() + "\n" : fit.result.full_report());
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
                job.fps ? "--fps" : "the track's");
  if (fit.result.termination == FitTermination::iteration_cap)
    std::printf("warning: the fit stopped at its cap of %d iterations before converging (last "
                "relative decrease %.2g, tolerance %.2g); the sidecar is usable, --iterations N "
                "lets it go further\n",
                options.max_iterations, fit.result.last_relative_decrease,
                options.relative_tolerance);
  std::printf("wrote %s\n", job.out.c_str());
  if (job.plot) {
    write_fit_plot(*job.plot, fit.result);
    std::printf("wrote %s (expression trajectory and energies, the paper's Fig. 3)\n",
                job.plot->c_str());
  }
}

Command fit_command() {
  return {"fit", "joint fit of identity, expressions and poses (Algorithm 1)", run_fit,
          usage().c_str()};
}

}  // namespace mien::cli
