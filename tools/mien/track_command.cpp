// `mien track shot.####.exr -o shot.landmarks.json`: 68-point landmarks through a sequence.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "frame_pool.hpp"
#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/image/sequence_lock.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/review/overlay.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/stage/track_refinement.hpp"
#include "mien/stage/track_stage.hpp"
#include "mien/track/fit_guided_track.hpp"
#include "mien/track/landmark_tracker.hpp"
#include "model_path.hpp"
#include "pipeline_jobs.hpp"
#include "progress.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien track PATTERN [RANGE] -o TRACK.json [--overlay REVIEW.####.png] [--predictor "
    "FILE]\n"
    "                  [--follow X,Y] [--detect-every-frame] [--threads N] [--fps R]\n"
    "       mien track PATTERN [RANGE] --refine-with FIT.json -o REFINED.json [--landmarks TRACK.json]\n"
    "                  [--model default|FILE] [--overlay REVIEW.####.png] [--predictor FILE]\n"
    "  PATTERN     the frames, e.g. shot.####.exr; RANGE e.g. 1001-1100 (default: every frame on "
    "disk)\n"
    "  --overlay   also write each frame with its points drawn, for review\n"
    "  --predictor a dlib 68-point shape predictor (default: libdlib-data's)\n"
    "  --follow    with several faces, follow the one nearest this point of the first frame\n"
    "  --threads   overlay frames written at once (default 0: one per core)\n"
    "  --refine-with  a joint fit of the track (mien fit): each point's confidence times\n"
    "              exp(-(r/3 sigma)^2), r its distance from the fit's landmark; frames where a\n"
    "              region's mean falls below 0.3 are predicted again from the fit's box. Fit the\n"
    "              result again. The track refined is the fit's own (--landmarks: its path)\n"
    "  --fps       the shot's frames per second, stated in the track (default: the frames'\n"
    "              framesPerSecond, which mien seq convert writes; none: unknown)\n";

// --overlay: each frame with its points drawn, for review.
void write_overlays(const TrackJob& job, const FrameSequence& sequence,
                    const LandmarkTrack& track) {
  if (!job.overlay) return;
  const FrameSequence overlay(*job.overlay);
  const SequenceLock lock(overlay);  // of two runs writing these overlays, one complete run wins
  // Each overlay frame is independent: read, drawn and written on `threads` threads.
  std::vector<int> numbers;
  for (const auto& frame : track.frames) numbers.push_back(frame.frame);
  for_each_frame(numbers, job.threads, "overlay", [&](int number) {
    write_image(overlay.path(number),
                draw_landmarks(read_image(sequence.path(number)), *track.find(number)));
  });
  std::printf("wrote overlays %s\n", overlay.pattern().c_str());
}

// `--refine-with FIT.json`: the fit's own track re-weighted by the fit's residuals, drifted
// frames predicted again (fit_guided_track.hpp). Refuses a fit of another track or model.
void refine(const TrackJob& job, const FrameSequence& sequence) {
  const std::string& fit_path = *job.refine_with;
  const std::string& out = job.out;
  const TrackerOptions& options = job.tracker;
  const FitSidecar fit = read_fit_sidecar(fit_path);
  std::string track_path = job.landmarks;
  if (track_path.empty())  // followed only to the bytes the fit recorded (provenance.hpp)
    track_path =
        locate_verified_reference(fit.landmarks, fit_path, "landmarks",
                                  "the track it was fitted to", "give it with --landmarks");
  const std::string model_file = resolve_model_path(job.model);
  check_outputs({fit_path, track_path, model_file, options.predictor_path}, {out});
  const auto shared_model = shared_face_model(model_file);  // read once per process
  const FaceModel& model = *shared_model;
  RefineReport report;
  const LandmarkTrack refined =
      refine_track_with_fit(sequence, track_path, fit, fit_path, model, options, &report);
  write_landmark_track(out, refined);
  std::printf("wrote %s: %s refined with %s (sigma %.2f px): %zu frames with a region below %.1f, "
              "%zu predicted again (mean residual on the %zu: %.2f -> %.2f px)\n",
              out.c_str(), track_path.c_str(), fit_path.c_str(), refined.refinement->sigma_px,
              report.flagged.size(), kRepredictConfidence, report.repredicted.size(),
              report.flagged.size(), report.mean_residual_before, report.mean_residual_after);
  if (!report.repredicted.empty())
    std::printf("predicted again: %s\n", format_frame_range(report.repredicted).c_str());
  std::printf("fit it again: mien fit --landmarks %s ...\n", out.c_str());
  write_overlays(job, sequence, refined);
}

TrackJob parse_track(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "overlay", "predictor", "follow", "threads", "refine-with",
                            "landmarks", "model", "fps"},
                    {"detect-every-frame"});
  TrackJob job;
  job.threads = thread_count(a.get_int("threads", 0, 0, 256));
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "track"}, std::string("\n") + kUsage);
  job.source = FrameSequence(a.positional()[0]).pattern();
  job.frames = a.positional().size() == 2 ? parse_frame_range(a.positional()[1])
                                          : FrameSequence(job.source).discover();
  if (job.frames.empty()) throw Error({job.source, {}, {}}, "no frames on disk match this pattern");
  job.out = a.require("out");
  job.fps = frame_rate_option(a);
  job.tracker.predictor_path = a.get("predictor", job.tracker.predictor_path);
  if (a.has("overlay")) job.overlay = a.get("overlay", "");
  job.tracker.detect_every_frame = a.has("detect-every-frame");
  if (a.has("follow")) {
    const std::string text = a.get("follow", "");
    const size_t comma = text.find(',');
    if (comma == std::string::npos) throw Error({{}, {}, "--follow"}, "expected X,Y in pixels");
    job.tracker.follow_point =
        Eigen::Vector2d(parse_double(text.substr(0, comma), "--follow (x)", -1e6, 1e6),
                        parse_double(text.substr(comma + 1), "--follow (y)", -1e6, 1e6));
  }
  if (a.has("refine-with")) job.refine_with = a.get("refine-with", "");
  job.landmarks = a.get("landmarks", "");
  job.model = a.get("model", "default");
  return job;
}

int run_track(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  run_track_job(parse_track(args));
  return 0;
}

}  // namespace

void run_track_job(const TrackJob& job) {
  const FrameSequence sequence(job.source);
  const std::vector<int>& frames = job.frames;
  const std::string& out = job.out;
  const std::optional<double>& fps = job.fps;
  require_frames_on_disk(sequence, frames);  // before minutes of work, not after
  const TrackerOptions& options = job.tracker;
  // Every source frame, the predictor, the track and every overlay frame: none may be another.
  std::vector<std::string> inputs = sequence_paths(sequence, frames), outputs = {out};
  inputs.push_back(options.predictor_path);
  if (job.overlay) {
    const std::vector<std::string> overlays = sequence_paths(FrameSequence(*job.overlay), frames);
    outputs.insert(outputs.end(), overlays.begin(), overlays.end());
  }
  check_outputs(inputs, outputs);
  if (job.refine_with) {
    refine(job, sequence);
    return;
  }
  ProgressBar bar("track");
  LandmarkTrack track = track_sequence(sequence, frames, options, [&](const ProgressStep& step) {
    bar.update(step.done, step.total);
    return true;
  });
  bar.finish();

  // No face in any frame: an error (exit 1, nothing written); some lost frames: a warning.
  require_a_face(track, {sequence.pattern(), {}, {}}, "no track written");
  const TrackSummary summary = summarize_track(track);
  const std::optional<double> header_fps = track.frame_rate;
  if (fps) track.frame_rate = fps;
  write_landmark_track(out, track);
  std::printf("wrote %s: %zu frames (%d detected, %d tracked, %zu lost)\n", out.c_str(),
              track.frames.size(), summary.detected, summary.tracked, summary.lost.size());
  if (track.pixel_aspect != 1)
    std::printf("pixel aspect %g: tracked in square pixels, points in the frame's pixels\n",
                track.pixel_aspect);
  if (track.frame_rate)
    std::printf("frame rate %s fps (%s)\n", format_frame_rate(*track.frame_rate).c_str(),
                !fps ? "the frames' framesPerSecond"
                : header_fps ? ("--fps; the frames state " + format_frame_rate(*header_fps)).c_str()
                             : "--fps");
  else
    std::printf("frame rate unknown: the frames state none (--fps R states it for the retime)\n");
  if (!summary.lost.empty())
    std::fprintf(stderr, "mien: warning: no face in %zu of %zu frames: %s\n", summary.lost.size(),
                 track.frames.size(), format_frame_range(summary.lost).c_str());
  if (summary.median_face_width_px < kSmallestTrackedFaceWidth)
    std::fprintf(stderr,
                 "mien: warning: the face is %.0f px wide (median of the frames with a face); the "
                 "detector and predictor work on faces from %.0f px, so its points are coarse "
                 "(upsampled pixels add no detail)\n",
                 summary.median_face_width_px, kSmallestTrackedFaceWidth);

  write_overlays(job, sequence, track);
}

Command track_command() {
  return {"track", "68-point landmark track of a frame sequence (dlib)", run_track, kUsage};
}

}  // namespace mien::cli
