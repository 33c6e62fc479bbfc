// `mien edit SOURCE.####.exr [RANGE] --alpha A ... -o EDITED.####.exr`: the whole edit in one
// command — track (or given landmarks), fit, edit and retime, flow, blend — then a before /
// after preview. Each stage is the job its subcommand runs (pipeline_jobs.hpp), built here from
// this command's flags, so `mien edit` gives exactly what the stages give one by one (and the
// nodes give the same frames, tests/ofx/edit_graph_test.sh). The flow and the blend run as one
// pass over the frames (edit_pass.hpp), with no flow files unless --keep-flow.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "command.hpp"
#include "edit_pass.hpp"
#include "edit_review.hpp"
#include "frame_pool.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"
#include "mien/base/run_lock.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/image/sequence_lock.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "model_path.hpp"
#include "option_flags.hpp"
#include "pipeline_jobs.hpp"
#include "preview.hpp"
#include "retime_flags.hpp"
#include "retime_plot.hpp"
#include "stage_times.hpp"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

// The usage; the flow's and the blend's flags from their option tables.
const std::string& usage() {
  static const std::string text =
      "usage: mien edit SOURCE.####.exr [RANGE] -o EDITED.####.exr (--alpha A | --edit EDIT.json)\n"
      "                 [--components a+b] [--frames F-L] [--neutral shot|model | --neutral-frame "
      "N]\n"
      "                 [--landmarks TRACK.json] [--refine] [--check] [--model default|FILE] "
      "[--work DIR] [--threads N]\n"
      "                 [--fps R] [--keep-flow]\n"
      "                 " +
      wrap_words(option_flag_synopsis(retime_option_table()) + " " +
                     option_flag_synopsis(expression_flow_option_table()) + " " +
                     option_flag_synopsis(boundary_blend_option_table()),
                 17, 17) +
      "\n"
      "  RANGE        the shot's frames, e.g. 1001-1100 (default: every frame on disk)\n"
      "  --alpha etc. the edit, as `mien retime` takes it (A < 1 suppresses, A > 1 exaggerates)\n"
      "  --retime etc. the retime's options, as `mien retime` takes them\n"
      "  --max-warp, --dis etc. the flow's and the blend's options, as `mien flow` and `mien "
      "blend`\n"
      "               take them\n"
      "  --landmarks  use this track instead of tracking the shot\n"
      "  --check      track and fit the edited frames too, and plot their strength against the "
      "target\n"
      "               (WORK/check.png, the closed loop)\n"
      "  --refine     track, fit, refine the track with the fit (mien track --refine-with), fit "
      "again;\n"
      "               off by default: on franck it did not lower the held-out jaw error "
      "(docs/tracking.md)\n"
      "  --fps        the shot's frames per second: the retime's limits in seconds and the "
      "preview\n"
      "               movie's rate (default: the frames' framesPerSecond through the track and "
      "fit;\n"
      "               none: 25, which the retime says it assumed)\n"
      "  --keep-flow  also write the flow frames (WORK/flow/flow.####.exr, as `mien flow` writes "
      "them);\n"
      "               by default each frame's flow is rendered in memory and blended at once\n"
      "  --work       where the sidecars, the flow frames and the preview go (default: the "
      "output's\n"
      "               folder, subfolder mien_edit); every stage's own checks apply to them\n"
      "Writes WORK/landmarks.json (with --refine also fit.unrefined.json, landmarks.refined.json), "
      "fit.json, retime.json (+ retime.png), with --keep-flow flow/flow.####.exr,\n"
      "the edited frames, WORK/contact_sheet.png (six frames across the edited section, its peak\n"
      "among them), WORK/fastest.png (twelve consecutive frames of the face where the source\n"
      "position moves fastest) and, when ffmpeg is present, WORK/before_after.mp4 (the section and "
      "a\n"
      "second either side).\n";
  return text;
}

// The edit a retime sidecar records (its `edit`, as to_json wrote it).
EditSpec edit_spec_of(const RetimeSidecar& retime, const std::string& path) {
  return parse_edit_spec(retime.edit.dump(), path);
}

int run_edit(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << usage();
    return 0;
  }
  const Arguments a(
      args,
      with_option_flags(
          with_option_flags(
              with_option_flags({"out", "alpha", "edit", "components", "frames", "neutral",
                                 "neutral-frame", "landmarks", "model", "work", "threads", "fps"},
                                retime_option_table()),
              expression_flow_option_table()),
          boundary_blend_option_table()),
      {"refine", "check", "keep-flow"});
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "edit"}, "\n" + usage());
  if (a.has("edit") == a.has("alpha")) throw Error({{}, {}, "--edit"}, "give either --edit FILE or --alpha A");
  const FrameSequence source(a.positional()[0]);
  const FrameSequence out(a.require("out"));
  const std::vector<int> frames =
      a.positional().size() == 2 ? parse_frame_range(a.positional()[1]) : source.discover();
  if (frames.empty()) throw Error({source.pattern(), {}, {}}, "no frames on disk match this pattern");
  const std::string range = format_frame_range(frames);
  // Every stage's values from the flags, before any stage runs: a bad one stops the edit
  // before it starts.
  RetimeOptions retime_options = read_retime_flags(a);
  // The retime takes the frame rate from the fit, which states --fps when it is given (as
  // `mien retime --fit` run on that fit would).
  retime_options.frame_rate.reset();
  const std::optional<EditSpec> flags_edit =
      a.has("alpha") ? std::optional<EditSpec>(read_edit_flags(a)) : std::nullopt;
  ExpressionFlowOptions flow_options;
  read_option_flags(a, expression_flow_option_table(), flow_options);
  BoundaryBlendOptions blend_options;
  read_option_flags(a, boundary_blend_option_table(), blend_options);
  const std::optional<double> fps = frame_rate_option(a);
  const int threads = thread_count(a.get_int("threads", 0, 0, 1024));
  const std::string model = a.get("model", "default");
  const fs::path work = a.has("work") ? fs::path(a.get("work", "")) : fs::path(out.pattern()).parent_path() / "mien_edit";
  // The edited frames against the source and a given track, before any stage runs or folder
  // is made: an edit written over its own source is refused now, not by the blend after the
  // track, fit, retime and flow. A folder that does not exist yet holds no input.
  if (const fs::path folder = fs::path(out.pattern()).parent_path();
      folder.empty() || fs::is_directory(folder)) {
    std::vector<std::string> inputs = sequence_paths(source, frames);
    if (a.has("landmarks")) inputs.push_back(a.get("landmarks", ""));
    check_outputs(inputs, sequence_paths(out, frames));
  }
  // Every file the edit writes in its work folder, before any stage runs or folder is made: a
  // before_after.mp4 that is a folder failed only after the whole edit (docs/reliability.md,
  // "Output paths"). A work folder that does not exist yet holds nothing in the way.
  if (fs::is_directory(work)) {
    std::vector<std::string> written = {"fit.json",          "retime.json", "retime.png",
                                        "contact_sheet.png", "fastest.png", "before_after.mp4"};
    if (!a.has("landmarks")) written.push_back("landmarks.json");
    if (a.has("refine"))
      written.insert(written.end(), {"fit.unrefined.json", "landmarks.refined.json"});
    if (a.has("check"))
      written.insert(written.end(), {"check.landmarks.json", "check.fit.json", "check.png"});
    for (const std::string& name : written) resolve_output_path((work / name).string());
  }
  const bool keep_flow = a.has("keep-flow");
  fs::create_directories(keep_flow ? work / "flow" : work);
  if (const fs::path folder = fs::path(out.pattern()).parent_path(); !folder.empty()) fs::create_directories(folder);
  // One edit at a time in a work folder and into an output pattern, for the whole run: two
  // runs into one --work folder mixed their sidecars, and the first exited 0 with the
  // second's frames. A second run is refused, naming the first (mien/base/run_lock.hpp).
  const RunLock work_lock((work / ".mien-edit.mien-lock").string(), work.string(), "mien edit",
                          RunLock::IfHeld::refuse);
  const SequenceLock output_lock(out, RunLock::IfHeld::refuse, "mien edit");
  if (!keep_flow && fs::exists(work / "flow"))
    std::fprintf(stderr,
                 "mien: warning: %s holds flow frames of an earlier run; this run writes none "
                 "(--keep-flow writes them), so they are not this edit's\n",
                 (work / "flow").string().c_str());
  const auto in_work = [&](const std::string& name) { return (work / name).string(); };
  StageTimes times;

  // The track of the source frames, or of the edited frames (--check).
  const auto track_job = [&](const std::string& pattern, const std::string& out_path) {
    TrackJob job;
    job.source = pattern;
    job.frames = frames;
    job.out = out_path;
    job.threads = thread_count(0);
    return job;
  };
  std::string landmarks = a.get("landmarks", "");
  if (landmarks.empty()) {
    landmarks = in_work("landmarks.json");
    TrackJob job = track_job(source.pattern(), landmarks);
    job.fps = fps;  // the track states the rate given
    times.run("mien track", [&] { run_track_job(job); });
  }
  // A given --landmarks may state no frame rate: --fps reaches every fit.
  const auto fit_job = [&](const std::string& track, const std::string& out_path) {
    FitJob job;
    job.landmarks = track;
    job.out = out_path;
    job.model = model;
    job.options = default_fit_options(FitOptions{}.method);
    job.fps = fps;
    job.quiet = true;
    return job;
  };
  if (a.has("refine")) {
    // The first fit keeps its own name: the refined track records it (provenance).
    times.run("mien fit", [&] { run_fit_job(fit_job(landmarks, in_work("fit.unrefined.json"))); });
    TrackJob refine = track_job(source.pattern(), in_work("landmarks.refined.json"));
    refine.refine_with = in_work("fit.unrefined.json");
    refine.landmarks = landmarks;
    refine.model = model;
    times.run("mien track", [&] { run_track_job(refine); });
    landmarks = refine.out;
  }
  times.run("mien fit", [&] { run_fit_job(fit_job(landmarks, in_work("fit.json"))); });
  RetimeJob retime;
  retime.fit = in_work("fit.json");
  retime.out = in_work("retime.json");
  retime.model = model;
  retime.edit = flags_edit;
  retime.edit_file = a.get("edit", "");
  retime.options = retime_options;
  retime.plot = in_work("retime.png");
  times.run("mien retime", [&] { run_retime_job(retime); });
  // The flow and the blend in one pass: the flow frames are written only with --keep-flow.
  const std::string flow = in_work("flow/flow.####.exr");
  FlowJob flow_job;
  flow_job.fit = in_work("fit.json");
  flow_job.retime = in_work("retime.json");
  flow_job.model = model;
  flow_job.source = source.pattern();
  flow_job.out = flow;
  flow_job.frames = frames;
  flow_job.options = flow_options;
  flow_job.threads = threads;
  BlendJob blend;
  blend.source = source.pattern();
  blend.retime = in_work("retime.json");
  blend.flow = flow;
  blend.out = out.pattern();
  blend.frames = frames;
  blend.options = blend_options;
  blend.threads = threads;
  blend.lock_output = false;  // held for the whole edit (output_lock)
  FaceBoxes faces;
  times.run("mien flow and blend", [&] {
    // The frames fastest.png frames the face in: their flow is rendered even where the edit
    // leaves them alone, for its box.
    const std::vector<int> previewed =
        review_edit(in_work("fit.json"), in_work("retime.json"), frames).fastest;
    faces = run_flow_and_blend_pass(flow_job, blend, keep_flow, previewed);
  });

  if (a.has("check")) {
    // The closed loop: the edited frames tracked and fitted like a shot of their own; their
    // strength against the target's, drawn into check.png beside the source and the target.
    times.run("mien track",
              [&] { run_track_job(track_job(out.pattern(), in_work("check.landmarks.json"))); });
    times.run("mien fit", [&] {
      run_fit_job(fit_job(in_work("check.landmarks.json"), in_work("check.fit.json")));
    });
    const auto shared_model = shared_face_model(resolve_model_path(model));  // read once per process
    const FaceModel& face_model = *shared_model;
    const FitSidecar fitted = read_fit_sidecar(in_work("fit.json")), refit = read_fit_sidecar(in_work("check.fit.json"));
    const RetimeSidecar retimed = read_retime_sidecar(in_work("retime.json"));
    write_retime_plot(in_work("check.png"), face_model, fitted, retimed, edit_spec_of(retimed, in_work("retime.json")),
                      &refit);
    std::printf("wrote %s (the edited components' strength: source, target, retimed faces and the re-fit of the "
                "edited frames)\n",
                in_work("check.png").c_str());
  }
  // The previews show the edit: its section and peak, and where the source position moves
  // fastest (where a retimed edit would pop), not frames the edit leaves alone.
  times.run("preview", [&] {
    write_edit_previews(source, out, faces, in_work("fit.json"), in_work("retime.json"), frames,
                        work.string());
  });
  times.print_summary();
  std::printf("edited %s frames %s -> %s\n", source.pattern().c_str(), range.c_str(), out.pattern().c_str());
  return 0;
}

}  // namespace

Command edit_command() {
  return {"edit", "the whole edit in one command: track, fit, retime, flow, blend, preview",
          run_edit, usage().c_str()};
}

}  // namespace mien::cli
