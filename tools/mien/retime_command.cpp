// `mien retime --fit shot.fit.json --edit edit.json -o shot.retime.json`: target
// expressions from an edit, and the source position per frame that realises them (the
// smooth retime, or the paper's DTW).
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/stage/retime_stage.hpp"
#include "model_path.hpp"
#include "option_flags.hpp"
#include "pipeline_jobs.hpp"
#include "retime_flags.hpp"
#include "retime_plot.hpp"

namespace mien::cli {

namespace {

// The options' flags and help lines come from retime_option_table().
const std::string& usage() {
  static const std::string text =
      "usage: mien retime --fit FIT.json (--edit EDIT.json | --alpha A [--frames F-L] "
      "[--components "
      "a+b]\n"
      "                   [--neutral-frame N | --neutral shot|model]) -o RETIME.json\n"
      "                   [--model default|FILE] [--fps R] [--band N] [--max-step N] [--max-hold "
      "N]\n"
      "                   [--ease 4] [--plot RETIME.png]\n"
      "                   " +
      wrap_words(option_flag_synopsis(retime_option_table()), 19, 19) +
      "\n"
      "  --alpha etc.   a magnitude edit (Eq. 25) without writing an edit file: A < 1 suppresses,\n"
      "                 A > 1 exaggerates\n"
      "  --components   named expressions to scale, a+b (a,b is accepted too)\n"
      "  --neutral      shot (default): scale about a frame of the shot (printed), model: about "
      "the\n"
      "                 model's neutral; --neutral-frame N: about frame N\n" +
      option_flag_help(retime_option_table()) +
      "  Limits are durations, converted with the shot's frame rate (--fps R, else the fit's\n"
      "  frame_rate, else 25 fps assumed, with a warning); --band N, --max-step N and --max-hold "
      "N\n"
      "  give one in frames instead (not with its -seconds flag). Options marked paper: are the\n"
      "  paper's DTW's (--retime paper), smooth: the smooth retime's. Frames whose landmarks were\n"
      "  lost are never copied (the smooth retime shows one only as itself).\n";
  return text;
}

RetimeJob parse_retime(const std::vector<std::string>& args) {
  const OptionTable<RetimeOptions>& table = retime_option_table();
  const Arguments a(args, with_option_flags({"fit", "edit", "out", "model", "alpha", "frames",
                                             "components", "neutral-frame", "neutral", "fps",
                                             "band", "max-step", "max-hold", "ease", "plot"},
                                            table));
  RetimeJob job;
  job.fit = a.require("fit");
  job.out = a.require("out");
  if (a.has("edit") == a.has("alpha"))
    throw Error({{}, {}, "--edit"}, "give either --edit FILE or --alpha A");
  // Every flag is checked before the model and the fit are read.
  job.options = read_retime_flags(a);
  if (a.has("alpha")) job.edit = read_edit_flags(a);
  job.edit_file = a.get("edit", "");
  job.model = a.get("model", "default");
  if (a.has("plot")) job.plot = a.get("plot", "");
  return job;
}

int run_retime(const std::vector<std::string>& args) {
  run_retime_job(parse_retime(args));
  return 0;
}

}  // namespace

void run_retime_job(const RetimeJob& job) {
  const RetimeOptions& options = job.options;
  const std::string& fit_path = job.fit;
  const std::string model_file = resolve_model_path(job.model);
  std::vector<std::string> outputs = {job.out};
  if (job.plot) outputs.push_back(*job.plot);
  check_outputs({fit_path, model_file, job.edit_file}, outputs);
  const auto shared_model = shared_face_model(model_file);  // read once per process
  const FaceModel& model = *shared_model;
  const EditSpec spec = job.edit ? *job.edit : read_edit_spec(job.edit_file);
  const RetimeStageResult stage = [&] {
    try {
      return retime_fit_file(model, fit_path, spec, options);
    } catch (const Error& error) {
      // The edit's own faults (its frames, names, neutral) are about the edit file.
      if (!error.context().file.empty() || job.edit) throw;
      throw Error({job.edit_file, error.context().frame, error.context().field}, error.message());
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
  write_retime_sidecar(job.out, stage.sidecar);
  std::printf(
      "retimed frames %d-%d: %d of %zu show another source position (at most %s frames away, "
      "largest step %s frames), cost %.4g\n",
      stage.sidecar.source_first, stage.sidecar.source_last, stage.summary.moved, stage.sidecar.frames.size(),
      format_source_position(stage.summary.largest_jump).c_str(),
      format_source_position(stage.summary.largest_step).c_str(), stage.sidecar.cost);
  std::printf("wrote %s\n", job.out.c_str());
  if (job.plot) {
    write_retime_plot(*job.plot, model, read_fit_sidecar(fit_path), stage.sidecar, spec);
    std::printf(
        "wrote %s (strength of the edited components and the DTW map, the paper's "
        "Fig. 5)\n",
        job.plot->c_str());
  }
}

Command retime_command() {
  return {"retime", "edit expressions and retime: source positions per frame (Eq. 25, §4, §5)",
          run_retime, usage().c_str()};
}

}  // namespace mien::cli
