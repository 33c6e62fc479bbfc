// `mien edit SOURCE.####.exr [RANGE] --alpha A ... -o EDITED.####.exr`: the whole edit in one
// command — track (or given landmarks), fit, edit and retime, flow, blend — then a before /
// after preview. Each stage is the subcommand of the same name run with the arguments this
// one derives, so `mien edit` gives exactly what the stages give one by one (and the nodes
// give the same frames, tests/ofx/edit_graph_test.sh).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "command.hpp"
#include "edit_review.hpp"
#include "mien/base/error.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "model_path.hpp"
#include "option_flags.hpp"
#include "preview.hpp"
#include "retime_flags.hpp"
#include "retime_plot.hpp"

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
      "                 [--fps R]\n"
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
      "  --work       where the sidecars, the flow frames and the preview go (default: the "
      "output's\n"
      "               folder, subfolder mien_edit); every stage's own checks apply to them\n"
      "Writes WORK/landmarks.json (with --refine also fit.unrefined.json, landmarks.refined.json), "
      "fit.json, retime.json (+ retime.png), flow/flow.####.exr,\n"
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

const Command& stage(const std::string& name) {
  for (const Command& command : commands())
    if (name == command.name) return command;
  throw Error({}, "no stage " + name);
}

// Runs one stage, with a heading, and stops the edit when it fails.
void run_stage(const std::string& name, const std::vector<std::string>& args) {
  std::printf("== mien %s\n", name.c_str());
  std::fflush(stdout);
  if (const int status = stage(name).run(args); status != 0)
    throw Error({{}, {}, name}, "the " + name + " stage failed (exit status " + std::to_string(status) + ")");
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
      {"refine", "check"});
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "edit"}, "\n" + usage());
  if (a.has("edit") == a.has("alpha")) throw Error({{}, {}, "--edit"}, "give either --edit FILE or --alpha A");
  const FrameSequence source(a.positional()[0]);
  const FrameSequence out(a.require("out"));
  const std::vector<int> frames =
      a.positional().size() == 2 ? parse_frame_range(a.positional()[1]) : source.discover();
  if (frames.empty()) throw Error({source.pattern(), {}, {}}, "no frames on disk match this pattern");
  const std::string range = format_frame_range(frames);
  {  // The retime's, the flow's and the blend's flags are read here too, so a bad one stops the
     // edit before it starts.
    read_retime_flags(a);
    ExpressionFlowOptions flow_options;
    read_option_flags(a, expression_flow_option_table(), flow_options);
    BoundaryBlendOptions blend_options;
    read_option_flags(a, boundary_blend_option_table(), blend_options);
  }
  const std::optional<double> fps = frame_rate_option(a);
  // Every stage that states or uses the rate gets the one given (the track and the fit state
  // it, the retime converts its limits with the fit's).
  std::vector<std::string> fps_args;
  if (fps) fps_args = {"--fps", a.get("fps", "")};
  const std::string threads = std::to_string(a.get_int("threads", 0, 0, 1024));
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
  fs::create_directories(work / "flow");
  if (const fs::path folder = fs::path(out.pattern()).parent_path(); !folder.empty()) fs::create_directories(folder);
  const auto in_work = [&](const std::string& name) { return (work / name).string(); };

  std::string landmarks = a.get("landmarks", "");
  if (landmarks.empty()) {
    landmarks = in_work("landmarks.json");
    std::vector<std::string> track = {source.pattern(), range, "-o", landmarks};
    track.insert(track.end(), fps_args.begin(), fps_args.end());
    run_stage("track", track);
  }
  // A given --landmarks may state no frame rate: --fps reaches every fit.
  const auto fit_args = [&](const std::string& track, const std::string& out) {
    std::vector<std::string> args = {"--landmarks", track, "--model", model, "--out", out, "--quiet"};
    args.insert(args.end(), fps_args.begin(), fps_args.end());
    return args;
  };
  if (a.has("refine")) {
    // The first fit keeps its own name: the refined track records it (provenance).
    run_stage("fit", fit_args(landmarks, in_work("fit.unrefined.json")));
    const std::string refined = in_work("landmarks.refined.json");
    run_stage("track", {source.pattern(), range, "--refine-with", in_work("fit.unrefined.json"), "--landmarks",
                        landmarks, "--model", model, "-o", refined});
    landmarks = refined;
  }
  run_stage("fit", fit_args(landmarks, in_work("fit.json")));
  std::vector<std::string> retime = {"--fit", in_work("fit.json"), "--model", model, "-o", in_work("retime.json"),
                                     "--plot", in_work("retime.png")};
  for (const char* option : {"alpha", "edit", "components", "frames", "neutral", "neutral-frame"})
    if (a.has(option)) retime.insert(retime.end(), {std::string("--") + option, a.get(option, "")});
  for (const std::string& arg : passed_option_flags(a, retime_option_table()))
    retime.push_back(arg);
  run_stage("retime", retime);
  const std::string flow = in_work("flow/flow.####.exr");
  std::vector<std::string> flow_args = {"--fit",
                                        in_work("fit.json"),
                                        "--retime",
                                        in_work("retime.json"),
                                        "--model",
                                        model,
                                        source.pattern(),
                                        range,
                                        "-o",
                                        flow,
                                        "--threads",
                                        threads};
  for (const std::string& arg : passed_option_flags(a, expression_flow_option_table()))
    flow_args.push_back(arg);
  run_stage("flow", flow_args);
  std::vector<std::string> blend_args = {
      source.pattern(), range,       "--retime", in_work("retime.json"), "--flow", flow, "-o",
      out.pattern(),    "--threads", threads};
  for (const std::string& arg : passed_option_flags(a, boundary_blend_option_table()))
    blend_args.push_back(arg);
  run_stage("blend", blend_args);

  if (a.has("check")) {
    // The closed loop: the edited frames tracked and fitted like a shot of their own; their
    // strength against the target's, drawn into check.png beside the source and the target.
    run_stage("track", {out.pattern(), range, "-o", in_work("check.landmarks.json")});
    run_stage("fit", fit_args(in_work("check.landmarks.json"), in_work("check.fit.json")));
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
  std::printf("== preview\n");
  // The previews show the edit: its section and peak, and where the source position moves
  // fastest (where a retimed edit would pop), not frames the edit leaves alone.
  write_edit_previews(source, out, FrameSequence(flow), in_work("fit.json"), in_work("retime.json"), frames,
                      work.string());
  std::printf("edited %s frames %s -> %s\n", source.pattern().c_str(), range.c_str(), out.pattern().c_str());
  return 0;
}

}  // namespace

Command edit_command() {
  return {"edit", "the whole edit in one command: track, fit, retime, flow, blend, preview",
          run_edit, usage().c_str()};
}

}  // namespace mien::cli
