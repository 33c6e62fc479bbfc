// `mien retime --fit shot.fit.json --edit edit.json -o shot.retime.json`: target
// expressions from an edit, and the source position per frame that realises them (the
// smooth retime, or the paper's DTW).
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/stage/retime_stage.hpp"
#include "model_path.hpp"
#include "retime_plot.hpp"

namespace mien::cli {

namespace {

const char* kUsage =
    "usage: mien retime --fit FIT.json (--edit EDIT.json | --alpha A [--frames F-L] [--components "
    "a+b]\n"
    "                   [--neutral-frame N | --neutral shot|model]) -o RETIME.json\n"
    "                   [--model default|FILE] [--fps R] [--band-seconds 2] [--max-jump-seconds "
    "0.24]\n"
    "                   [--max-hold-seconds 0.48] [--band N] [--max-step N] [--max-hold N] [--bias "
    "1]\n"
    "                   [--component-weight 10] [--ease 4] [--plot RETIME.png]\n"
    "                   [--retime smooth|paper] [--min-speed 0.25] [--max-speed 3]\n"
    "                   [--max-acceleration 6.25] [--reach-cm 1] [--opening-tolerance-cm 0.15]\n"
    "                   [--eye-opening-tolerance-cm 0.3] [--speed-cost 0.5]\n"
    "  --alpha etc.  a magnitude edit (Eq. 25) without writing an edit file: A < 1 suppresses, A > "
    "1 exaggerates\n"
    "  --components  named expressions to scale, a+b (a,b is accepted too)\n"
    "  --neutral     shot (default): scale about a frame of the shot (printed), model: about the\n"
    "                model's neutral; --neutral-frame N: about frame N\n"
    "  --retime      smooth (default): frame t is its own source wherever the expression flow\n"
    "                from it reaches the target (residual within --reach-cm, the mouth opened\n"
    "                no wider than frame t's by --opening-tolerance-cm, an eye by\n"
    "                --eye-opening-tolerance-cm); elsewhere the source position moves smoothly\n"
    "                (--min-speed..--max-speed source frames per output frame, the speed\n"
    "                changing at most --max-acceleration per second, a pace other than the\n"
    "                shot's costing --speed-cost per frame), between frames interpolated by\n"
    "                optical flow. paper: the paper's DTW, whole frames with holds and jumps\n"
    "  Limits are durations, converted with the shot's frame rate (--fps R, else the fit's\n"
    "  frame_rate, else 25 fps assumed, with a warning): the map draws from at most 2 s away\n"
    "  (--band-seconds; --band N in frames); with --retime paper a source frame shows at most\n"
    "  0.48 s and the map jumps at most 0.24 s at once (--max-hold-seconds, --max-jump-seconds;\n"
    "  --max-hold N, --max-step N in frames, not with their -seconds flag). Frames whose\n"
    "  landmarks were lost are never copied (the smooth retime shows one only as itself)\n";

// The magnitude edit the flags describe (the same fields an edit file holds).
EditSpec edit_from_flags(const Arguments& a) {
  ExpressionEdit edit;
  edit.kind = ExpressionEdit::Kind::magnitude;
  edit.alpha = a.get_double("alpha", 1.0, -1e3, 1e3);
  if (a.has("frames")) {
    const std::vector<int> frames = parse_frame_range(a.get("frames", ""));
    if (frames.back() - frames.front() + 1 != static_cast<int>(frames.size()))
      throw Error({{}, {}, "--frames"}, "must be one run FIRST-LAST");
    edit.first_frame = frames.front();
    edit.last_frame = frames.back();
  }
  if (a.has("neutral-frame") && a.has("neutral"))
    throw Error({{}, {}, "--neutral"}, "give either --neutral or --neutral-frame, not both");
  if (a.has("neutral-frame"))
    edit.neutral_frame = a.get_int("neutral-frame", 0, -2'000'000'000, 2'000'000'000);
  if (a.has("neutral")) {
    const std::string neutral = a.get("neutral", "");
    if (neutral != "shot" && neutral != "model")
      throw Error({{}, {}, "--neutral"}, "'" + neutral + "' is not one of shot, model");
    edit.model_neutral = neutral == "model";
  }
  if (a.has("components"))
    edit.components = parse_expression_names(a.get("components", ""), "--components");
  EditSpec spec;
  spec.ease_frames = a.get_int("ease", spec.ease_frames, 0, 100000);
  spec.edits = {edit};
  return spec;
}

int run_retime(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(
      args, {"fit", "edit", "out", "model", "alpha", "frames", "components", "neutral-frame", "neutral",
             "component-weight", "fps", "band-seconds", "max-jump-seconds", "max-hold-seconds",
             "band", "max-step", "max-hold", "bias", "ease", "plot", "retime", "min-speed", "max-speed",
             "max-acceleration", "reach-cm", "opening-tolerance-cm", "eye-opening-tolerance-cm", "speed-cost"});
  const std::string fit_path = a.require("fit"), out = a.require("out");
  if (a.has("edit") == a.has("alpha"))
    throw Error({{}, {}, "--edit"}, "give either --edit FILE or --alpha A");
  // Every flag is checked before the model and the fit are read.
  RetimeOptions options;
  options.component_weight = a.get_double("component-weight", options.component_weight, 0, 1e6);
  options.frame_rate = frame_rate_option(a);
  // Each limit in seconds or in frames, not both: which one wins would be a guess.
  for (const char* limit : {"band", "max-hold"})
    if (a.has(limit) && a.has(std::string(limit) + "-seconds"))
      throw Error({{}, {}, std::string("--") + limit},
                  std::string("give --") + limit + " (frames) or --" + limit +
                      "-seconds, not both");
  if (a.has("max-step") && a.has("max-jump-seconds"))
    throw Error({{}, {}, "--max-step"},
                "give --max-step (frames) or --max-jump-seconds, not both");
  options.method = parse_retime_method(a.get("retime", retime_method_name(options.method)));
  if (options.method == RetimeMethod::smooth)
    for (const char* paper_only : {"max-step", "max-hold", "max-jump-seconds", "max-hold-seconds"})
      if (a.has(paper_only))
        throw Error({{}, {}, std::string("--") + paper_only},
                    "limits the paper's DTW: give --retime paper with it (the smooth retime's limits are "
                    "--min-speed, --max-speed, --max-acceleration)");
  options.speed.min_speed = a.get_double("min-speed", options.speed.min_speed, 0, 1);
  options.speed.max_speed = a.get_double("max-speed", options.speed.max_speed, 1, 100);
  options.speed.max_acceleration = a.get_double("max-acceleration", options.speed.max_acceleration, 1e-6, 1e5);
  options.speed.speed_cost = a.get_double("speed-cost", options.speed.speed_cost, 0, 1e6);
  options.reach.max_residual_cm = a.get_double("reach-cm", options.reach.max_residual_cm, 0, 100);
  options.reach.opening_tolerance_cm =
      a.get_double("opening-tolerance-cm", options.reach.opening_tolerance_cm, 0, 100);
  options.reach.eye_opening_tolerance_cm =
      a.get_double("eye-opening-tolerance-cm", options.reach.eye_opening_tolerance_cm, 0, 100);
  RetimeLimitsInSeconds& seconds = options.seconds;
  seconds.band = a.get_double("band-seconds", seconds.band, 0, 1e5);
  seconds.max_jump = a.get_double("max-jump-seconds", seconds.max_jump, 1e-6, 1e5);
  seconds.max_hold = a.get_double("max-hold-seconds", seconds.max_hold, 0, 1e5);
  if (a.has("band")) options.band_frames = a.get_int("band", 0, 0, 100000);  // 0: the identity map
  if (a.has("max-step")) options.max_step_frames = a.get_int("max-step", 0, 1, 100);
  if (a.has("max-hold")) options.max_hold_frames = a.get_int("max-hold", 0, 0, 100);
  options.dtw.bias = a.get_double("bias", options.dtw.bias, 0, 1e6);
  const std::optional<EditSpec> flags_edit =
      a.has("alpha") ? std::optional<EditSpec>(edit_from_flags(a)) : std::nullopt;
  const std::string model_file = resolve_model_path(a.get("model", "default"));
  std::vector<std::string> outputs = {out};
  if (a.has("plot")) outputs.push_back(a.get("plot", ""));
  check_outputs({fit_path, model_file, a.get("edit", "")}, outputs);
  const auto shared_model = shared_face_model(model_file);  // read once per process
  const FaceModel& model = *shared_model;
  const EditSpec spec = flags_edit ? *flags_edit : read_edit_spec(a.get("edit", ""));
  const RetimeStageResult stage = [&] {
    try {
      return retime_fit_file(model, fit_path, spec, options);
    } catch (const Error& error) {
      // The edit's own faults (its frames, names, neutral) are about the edit file.
      if (!error.context().file.empty() || !a.has("edit")) throw;
      throw Error({a.get("edit", ""), error.context().frame, error.context().field},
                  error.message());
    }
  }();
  const EditedShot& edited = stage.edited;
  for (size_t e = 0; e < spec.edits.size(); ++e) {
    if (spec.edits[e].kind != ExpressionEdit::Kind::magnitude) continue;
    if (!edited.neutral_frames[e])
      std::printf("edit %zu: neutral: the model's\n", e + 1);
    else if (spec.edits[e].neutral_frame)
      std::printf("edit %zu: neutral: frame %d (as given)\n", e + 1, *edited.neutral_frames[e]);
    else
      std::printf("edit %zu: neutral: frame %d (%s; --neutral-frame N or --neutral model to "
                  "choose)\n",
                  e + 1, *edited.neutral_frames[e],
                  spec.edits[e].components.empty()
                      ? "the tracked frame nearest the model's neutral"
                      : "the tracked frame at the 10th percentile of the edited components' "
                        "strength");
  }
  const RetimeLimits& limits = stage.limits;
  for (const std::string& warning : limits.warnings)
    std::fprintf(stderr, "mien: warning: %s\n", warning.c_str());
  const char* rate_from = limits.frame_rate_source == FrameRateSource::option ? "--fps"
                          : limits.frame_rate_source == FrameRateSource::fit  ? "the fit's"
                                                                               : "assumed";
  if (options.method == RetimeMethod::paper)
    std::printf("paper's DTW at %s fps (%s): band %d, max step %d, max hold %d frames\n",
                format_frame_rate(limits.frame_rate).c_str(), rate_from, limits.dtw.band, limits.dtw.max_step,
                limits.dtw.max_hold);
  else
    std::printf("smooth retime at %s fps (%s): band %d frames, speed %g to %g source frames per frame, "
                "changing at most %g per frame; the flow from frame t reaches its target on %d of %zu frames\n",
                format_frame_rate(limits.frame_rate).c_str(), rate_from, limits.dtw.band, options.speed.min_speed,
                options.speed.max_speed, limits.max_acceleration_frames, stage.summary.flow_reaches,
                stage.sidecar.frames.size());
  write_retime_sidecar(out, stage.sidecar);
  std::printf(
      "retimed frames %d-%d: %d of %zu show another source position (at most %s frames away, "
      "largest step %s frames), cost %.4g\n",
      stage.sidecar.source_first, stage.sidecar.source_last, stage.summary.moved, stage.sidecar.frames.size(),
      format_source_position(stage.summary.largest_jump).c_str(),
      format_source_position(stage.summary.largest_step).c_str(), stage.sidecar.cost);
  std::printf("wrote %s\n", out.c_str());
  if (a.has("plot")) {
    write_retime_plot(a.get("plot", ""), model, read_fit_sidecar(fit_path), stage.sidecar, spec);
    std::printf("wrote %s (strength of the edited components and the DTW map, the paper's "
                "Fig. 5)\n",
                a.get("plot", "").c_str());
  }
  return 0;
}

}  // namespace

Command retime_command() {
  return {"retime", "edit expressions and retime: source positions per frame (Eq. 25, §4, §5)", run_retime, kUsage};
}

}  // namespace mien::cli
