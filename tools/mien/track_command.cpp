// `mien track shot.####.exr -o shot.landmarks.json`: 68-point landmarks through a sequence.
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/error.hpp"
#include "mien/frame_sequence.hpp"
#include "mien/landmark_tracker.hpp"
#include "mien/overlay.hpp"
#include "mien/output_check.hpp"
#include "mien/sequence_lock.hpp"
#include "progress.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien track PATTERN [RANGE] -o TRACK.json [--overlay REVIEW.####.png] [--predictor "
    "FILE]\n"
    "                  [--follow X,Y] [--detect-every-frame]\n"
    "  PATTERN     the frames, e.g. shot.####.exr; RANGE e.g. 1001-1100 (default: every frame on "
    "disk)\n"
    "  --overlay   also write each frame with its points drawn, for review\n"
    "  --predictor a dlib 68-point shape predictor (default: libdlib-data's)\n"
    "  --follow    with several faces, follow the one nearest this point of the first frame\n";

int run_track(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args, {"out", "overlay", "predictor", "follow"}, {"detect-every-frame"});
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "track"}, std::string("\n") + kUsage);
  const FrameSequence sequence(a.positional()[0]);
  const std::vector<int> frames =
      a.positional().size() == 2 ? parse_frame_range(a.positional()[1]) : sequence.discover();
  if (frames.empty())
    throw Error({sequence.pattern(), {}, {}}, "no frames on disk match this pattern");
  const std::string out = a.require("out");

  TrackerOptions options;
  options.predictor_path = a.get("predictor", options.predictor_path);
  // Every source frame, the predictor, the track and every overlay frame: none may be another.
  std::vector<std::string> inputs = sequence_paths(sequence, frames), outputs = {out};
  inputs.push_back(options.predictor_path);
  if (a.has("overlay")) {
    const std::vector<std::string> overlays =
        sequence_paths(FrameSequence(a.get("overlay", "")), frames);
    outputs.insert(outputs.end(), overlays.begin(), overlays.end());
  }
  check_outputs(inputs, outputs);
  options.detect_every_frame = a.has("detect-every-frame");
  if (a.has("follow")) {
    const std::string text = a.get("follow", "");
    const size_t comma = text.find(',');
    if (comma == std::string::npos) throw Error({{}, {}, "--follow"}, "expected X,Y in pixels");
    options.follow_point =
        Eigen::Vector2d(parse_double(text.substr(0, comma), "--follow (x)", -1e6, 1e6),
                        parse_double(text.substr(comma + 1), "--follow (y)", -1e6, 1e6));
  }
  ProgressBar bar("track");
  const LandmarkTrack track = track_sequence(sequence, frames, options, [&](int done, int total) {
    bar.update(done, total);
    return true;
  });
  bar.finish();
  write_landmark_track(out, track);

  int detected = 0, tracked = 0, lost = 0;
  for (const auto& frame : track.frames)
    (frame.state == TrackState::detected  ? detected
     : frame.state == TrackState::tracked ? tracked
                                          : lost)++;
  std::printf("wrote %s: %zu frames (%d detected, %d tracked, %d lost)\n", out.c_str(),
              track.frames.size(), detected, tracked, lost);

  if (a.has("overlay")) {
    const FrameSequence overlay(a.get("overlay", ""));
    const SequenceLock lock(overlay);  // of two runs writing these overlays, one complete run wins
    ProgressBar overlay_bar("overlay");
    int done = 0;
    for (const auto& frame : track.frames) {
      write_image(overlay.path(frame.frame),
                  draw_landmarks(read_image(sequence.path(frame.frame)), frame));
      overlay_bar.update(++done, static_cast<int>(track.frames.size()));
    }
    overlay_bar.finish();
    std::printf("wrote overlays %s\n", overlay.pattern().c_str());
  }
  return 0;
}

}  // namespace

Command track_command() {
  return {"track", "68-point landmark track of a frame sequence (dlib)", run_track};
}

}  // namespace mien::cli
