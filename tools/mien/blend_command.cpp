// `mien blend SOURCE.####.exr --retime R --flow flow.####.exr -o edited.####.exr`: the
// edited frames (§4): the source at position s(t) (a frame, or the two around it interpolated)
// warped through the face flow, the background flow and the MLS boundary correction,
// composited into frame t.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>

#include "arguments.hpp"
#include "blend_pass.hpp"
#include "command.hpp"
#include "frame_pool.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image_view.hpp"
#include "mien/image/output_check.hpp"
#include "mien/image/sequence_lock.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/flow_image.hpp"
#include "mien/pixels/frame_interpolation.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "mien/stage/blend_stage.hpp"
#include "mien/stage/retime_stage.hpp"
#include "option_flags.hpp"
#include "pipeline_jobs.hpp"

namespace mien::cli {
namespace {

// The usage, its option lines from the blend's option table.
const std::string& usage() {
  static const std::string text =
      "usage: mien blend SOURCE.####.exr --retime RETIME.json --flow FLOW.####.exr [RANGE]\n"
      "                  -o EDITED.####.exr " +
      option_flag_synopsis(boundary_blend_option_table()) +
      " [--threads N]\n"
      "  SOURCE     the shot's frames; RANGE the output frames (default: every frame of the "
      "retime)\n"
      "  --flow     `mien flow`'s images for the same retime sidecar\n" +
      option_flag_help(boundary_blend_option_table()) +
      "  --threads  frames rendered at once (default: one per core); the output is the same\n"
      "Beyond the correction's reach the output is the source frame bit for bit; channels,\n"
      "windows, pixel type and premultiplication are kept; extra channels (e.g. Z) are frame t's.\n"
      "Prints the seam measure (docs/blend.md): the worst frame's gradient energy along the "
      "seam.\n";
  return text;
}

// The source image at position s: the frame itself, or the two around it interpolated by
// optical flow (frame_interpolation.hpp), as the Retime DTW node renders it.
Image read_source_at(const FrameSequence& source, double s) {
  const int before = static_cast<int>(std::floor(s));
  Image image = read_image(source.path(before));
  if (s == before) return image;
  const Image after = read_image(source.path(before + 1));
  const Image first = image;
  const FrameInterpolationPlan plan = plan_frame_interpolation(view_of(first), view_of(after));
  render_interpolated_frame(view_of(first), view_of(after), s - before, plan, view_of(image),
                            window_in_image_coordinates(image));
  return image;
}

// The source frames position s shows: the one at or before it, and the next when s lies between.
std::vector<int> source_frames(double s) {
  const int before = static_cast<int>(std::floor(s));
  return s == before ? std::vector<int>{before} : std::vector<int>{before, before + 1};
}

BlendJob parse_blend(const std::vector<std::string>& args) {
  const Arguments a(
      args, with_option_flags({"retime", "flow", "out", "threads"}, boundary_blend_option_table()));
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "blend"}, "\n" + usage());
  BlendJob job;
  job.retime = a.require("retime");
  job.source = FrameSequence(a.positional()[0]).pattern();
  job.flow = FrameSequence(a.require("flow")).pattern();
  job.out = FrameSequence(a.require("out")).pattern();
  read_option_flags(a, boundary_blend_option_table(), job.options);
  job.threads = thread_count(a.get_int("threads", 0, 0, 1024));
  if (a.positional().size() == 2) job.frames = parse_frame_range(a.positional()[1]);
  return job;
}

int run_blend(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << usage();
    return 0;
  }
  run_blend_job(parse_blend(args));
  return 0;
}

}  // namespace

BlendPass prepare_blend_pass(const BlendJob& job, bool flow_files) {
  const std::string& retime_path = job.retime;
  const FrameSequence source(job.source), flow(job.flow), out(job.out);
  job.options.validate();  // before any file is read
  BlendPass pass;
  const RetimeSidecar retime = read_retime_sidecar(retime_path);
  require_fresh_retime(retime, retime_path);
  pass.retime_checksum = crc32_of_file(retime_path);
  for (const RetimeFrame& frame : retime.frames)
    pass.source_of[frame.frame] = frame.source_position;
  if (job.frames) {
    pass.frames = *job.frames;
  } else {
    for (const auto& [t, j] : pass.source_of) pass.frames.push_back(t);
  }
  const std::vector<int>& frames = pass.frames;
  // No output frame may be an input: a source frame, a flow frame or the retime sidecar.
  std::vector<std::string> inputs = sequence_paths(source, frames), outputs = sequence_paths(out, frames);
  if (flow_files)
    for (const std::string& path : sequence_paths(flow, frames)) inputs.push_back(path);
  for (const int t : frames)
    if (const auto found = pass.source_of.find(t); found != pass.source_of.end())
      for (const int j : source_frames(found->second)) inputs.push_back(source.path(j));
  inputs.push_back(retime_path);
  check_outputs(inputs, outputs);

  // Everything is checked before the first frame is written: every frame t, its source frame
  // j and its flow exist, agree in size, and the flow was made from this retime sidecar.
  std::vector<int> unseen;  // frames whose data window lies outside the display window
  for (const int t : frames) {
    const auto found = pass.source_of.find(t);
    if (found == pass.source_of.end())
      throw Error({retime_path, t, {}}, "no such output frame in the retime sidecar");
    const ImageHeader target = read_image_header(source.path(t));
    blend_warped_channels(target.channels, source.path(t), t);
    if (!overlaps(target.data_window, target.display_window)) unseen.push_back(t);
    for (const int j : source_frames(found->second)) {
      const ImageHeader from = read_image_header(source.path(j));
      if (!(from.display_window == target.display_window) || !(from.data_window == target.data_window) ||
          from.channels != target.channels)
        throw Error({source.path(j), j, {}},
                    "its size, windows or channels differ from frame " + std::to_string(t) +
                        "'s, which it is copied into");
    }
    if (!flow_files) continue;
    const ImageHeader face_flow = read_image_header(flow.path(t));
    if (!(face_flow.display_window == target.display_window))
      throw Error({flow.path(t), t, {}}, "its display window differs from the source frame's");
    if (face_flow.channels.size() < 4) throw Error({flow.path(t), t, "channels"}, "a flow image has R, G, B, A");
    const FlowProvenance provenance = read_flow_provenance(face_flow.attributes, flow.path(t));
    if (provenance.retime_checksum != pass.retime_checksum)
      throw Error({flow.path(t), t, "mien:retime_checksum"},
                  "made from another retime sidecar (" + hex32(provenance.retime_checksum) +
                      ") than " + retime_path + " (" + hex32(pass.retime_checksum) +
                      "): run `mien flow` again");
    if (provenance.frame != t || provenance.source_position != found->second)
      throw Error({flow.path(t), t, "mien:frame"}, "is the flow of frame " + std::to_string(provenance.frame) +
                                                      " (from " + format_source_position(provenance.source_position) + ")");
  }

  // Such a frame is edited like any other, but no pixel of the edit is seen: most likely a
  // plate rendered with a wrong data window, which the user should hear of.
  if (!unseen.empty())
    std::fprintf(stderr,
                 "mien: warning: %s: the data window of %zu frame(s) (%s) lies entirely outside "
                 "its display window: nothing of those frames, or of their edit, is seen\n",
                 source.path(unseen.front()).c_str(), unseen.size(),
                 format_frame_range(unseen).c_str());
  return pass;
}

double blend_and_write_frame(const BlendJob& job, const BlendPass& pass, BoundaryBlendStage& stage,
                             int t, const Image& target, const Image& face_flow) {
  const FrameSequence source(job.source), out(job.out);
  const double s = pass.source_of.at(t);
  const Image source_image = s == t ? Image{} : read_source_at(source, s);
  BlendStageFrame frame;
  frame.target = view_of(target);
  frame.source = view_of(source_image);
  frame.same_frame = s == t;
  frame.face_flow = view_of(face_flow);
  frame.warped_channels = blend_warped_channels(target.channels, source.path(t), t);
  Image edited = target;
  const auto plan =
      stage.render(frame, job.options, view_of(edited), window_in_image_coordinates(edited));
  write_image(out.path(t), edited);
  return BoundaryBlendStage::seam_ratio(frame, *plan, view_of(edited));
}

void BlendTally::add(bool left_alone, double seam, int t) {
  const std::lock_guard<std::mutex> lock(mutex_);
  left_alone_ += left_alone;
  if (!left_alone && seam > worst_seam_) worst_seam_ = seam, worst_seam_frame_ = t;
}

void BlendTally::print(const std::string& out, size_t frames) const {
  std::printf("wrote %s: %zu frames (%d left alone by the edit)\n", out.c_str(), frames,
              left_alone_);
  if (worst_seam_frame_ >= 0)
    std::printf(
        "seam: gradient energy along the blend's seams at most %.3f x the source's (frame %d; "
        "docs/blend.md)\n",
        worst_seam_, worst_seam_frame_);
}

void run_blend_job(const BlendJob& job) {
  const BlendPass pass = prepare_blend_pass(job, true);
  const FrameSequence source(job.source), flow(job.flow), out(job.out);
  // One blend at a time into an output pattern: two runs of different edits into one -o both
  // exited 0 with their frames mixed. The second is refused, naming the first.
  std::optional<SequenceLock> lock;
  if (job.lock_output) lock.emplace(out, RunLock::IfHeld::refuse, "mien blend");

  BoundaryBlendStage stage;  // plans are not kept: each frame is rendered once, whole
  BlendTally tally;
  for_each_frame(pass.frames, job.threads, "blend", [&](int t) {
    const Image target = read_image(source.path(t));
    const Image face_flow = read_image(flow.path(t));
    if (read_flow_provenance(face_flow.attributes, flow.path(t)).leaves_alone) {
      write_image(out.path(t), target);  // the edit leaves this frame alone: I_t as it is
      tally.add(true, 0, t);
      return;
    }
    tally.add(false, blend_and_write_frame(job, pass, stage, t, target, face_flow), t);
  });
  tally.print(out.pattern(), pass.frames.size());
}

Command blend_command() {
  return {"blend", "edited frames: face flow, background flow, MLS blend (§4)", run_blend,
          usage().c_str()};
}

}  // namespace mien::cli
