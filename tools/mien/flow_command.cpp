// `mien flow --fit F --retime R SOURCE.####.exr -o flow.####.exr`: the expression flow of
// every retimed frame (Eq. 24), as EXR images a compositor's own warp can use too.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "arguments.hpp"
#include "command.hpp"
#include "frame_pool.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image_view.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/pixels/flow_image.hpp"
#include "mien/stage/flow_stage.hpp"
#include "model_path.hpp"
#include "option_flags.hpp"
#include "pipeline_jobs.hpp"

namespace mien::cli {
namespace {

// The usage, its option lines from the flow's option table.
const std::string& usage() {
  static const std::string text =
      "usage: mien flow --fit FIT.json --retime RETIME.json SOURCE.####.exr [RANGE] -o "
      "FLOW.####.exr\n"
      "                 [--model default|FILE] " +
      option_flag_synopsis(expression_flow_option_table()) +
      " [--threads N]\n"
      "  SOURCE      the shot's frames (their size and windows are the flow's)\n"
      "  RANGE       output frames to write, e.g. 1001-1100 (default: every frame of the "
      "retime)\n" +
      option_flag_help(expression_flow_option_table()) +
      "  --threads   frames rendered at once (default: one per core); the output is the same\n"
      "Each output frame: R, G = backward displacement in pixels (output pixel p samples the\n"
      "source at position s(t), a frame or two interpolated, at p + (R, G)), B = 0, A = face\n"
      "matte; float EXR (docs/formats.md).\n";
  return text;
}

FlowJob parse_flow(const std::vector<std::string>& args) {
  const Arguments a(args, with_option_flags({"fit", "retime", "out", "model", "threads"},
                                            expression_flow_option_table()));
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "flow"}, "\n" + usage());
  FlowJob job;
  job.fit = a.require("fit");
  job.retime = a.require("retime");
  job.source = FrameSequence(a.positional()[0]).pattern();
  job.out = FrameSequence(a.require("out")).pattern();
  read_option_flags(a, expression_flow_option_table(), job.options);
  job.threads = thread_count(a.get_int("threads", 0, 0, 1024));
  job.model = a.get("model", "default");
  if (a.positional().size() == 2) job.frames = parse_frame_range(a.positional()[1]);
  return job;
}

int run_flow(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << usage();
    return 0;
  }
  run_flow_job(parse_flow(args));
  return 0;
}

}  // namespace

void run_flow_job(const FlowJob& job) {
  const std::string &fit_path = job.fit, &retime_path = job.retime;
  const FrameSequence source(job.source), out(job.out);
  const ExpressionFlowOptions& options = job.options;
  const int threads = job.threads;
  const std::string model_path = resolve_model_path(job.model);
  const auto shared_model = shared_face_model(model_path);  // read once per process
  const auto fit = std::make_shared<const FitSidecar>(read_fit_sidecar(fit_path));
  const auto retime = std::make_shared<const RetimeSidecar>(read_retime_sidecar(retime_path));
  const ExpressionFlowStage stage(shared_model, fit, fit_path, retime, retime_path);
  const EditFrames& edit = stage.frames();
  const std::vector<int> frames = job.frames ? *job.frames : edit.frames();

  // Everything is checked before the first frame is written.
  std::vector<std::string> inputs = sequence_paths(source, frames);
  for (const std::string& path : {fit_path, retime_path, model_path}) inputs.push_back(path);
  check_outputs(inputs, sequence_paths(out, frames));
  for (const int t : frames) {
    if (!edit.has_frame(t)) throw Error({retime_path, t, {}}, "no such output frame in the retime sidecar");
    check_frame_matches_fit(read_image_header(source.path(t)), *fit, source.path(t), t);
  }
  const uint32_t retime_checksum = crc32_of_file(retime_path);

  std::mutex mutex;
  double largest = 0;
  int left_alone = 0;
  for_each_frame(frames, threads, "flow", [&](int t) {
    const ImageHeader header = read_image_header(source.path(t));
    Image flow = make_flow_image(header);
    stage.render(t, options, view_of(flow), window_in_image_coordinates(flow));
    const bool alone = edit.leaves_alone(t);
    flow.attributes = flow_provenance(retime_checksum, t, edit.source_position(t), alone);
    write_image(out.path(t), flow);
    const double frame_largest = largest_face_displacement(flow);
    const std::lock_guard<std::mutex> lock(mutex);
    largest = std::max(largest, frame_largest);
    left_alone += alone;
  });
  std::printf("wrote %s: %zu frames (%d left alone by the edit), largest displacement %.1f px\n",
              out.pattern().c_str(), frames.size(), left_alone, largest);
}

Command flow_command() {
  return {"flow", "expression flow images of a retimed edit (Eq. 24)", run_flow, usage().c_str()};
}

}  // namespace mien::cli
