// `mien landmarks convert IN -o OUT`: landmark tracks between per-frame .pts files and the
// JSON track.
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/image/output_check.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien landmarks convert IN -o OUT [--size WxH | --image PATTERN]\n"
    "  IN, OUT   a JSON track (*.json) or a .pts sequence pattern (shot.####.pts)\n"
    "  --size    frame size in pixels, needed when reading .pts files (they do not record it)\n"
    "  --image   or take the size from the first frame of this image sequence\n";

bool is_json(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

// The frame size for .pts input: --size WxH, or the display window of --image's first frame.
std::pair<int, int> frame_size(const Arguments& a) {
  if (a.has("size")) {
    // Each side whole, 1 to 1,000,000 pixels (sscanf's %d wrapped 99999999999 to 1215752191).
    const std::string text = a.get("size", "");
    const size_t x = text.find('x');
    if (x == std::string::npos)
      throw Error({{}, {}, "--size"}, "expected WIDTHxHEIGHT, e.g. 360x288");
    return {parse_int(text.substr(0, x), "--size (width)", 1, 1'000'000),
            parse_int(text.substr(x + 1), "--size (height)", 1, 1'000'000)};
  }
  if (a.has("image")) {
    const FrameSequence images(a.get("image", ""));
    const auto frames = images.discover();
    if (frames.empty())
      throw Error({images.pattern(), {}, {}}, "no frames on disk match this pattern");
    const ImageHeader header = read_image_header(images.path(frames.front()));
    return {header.display_window.width, header.display_window.height};
  }
  throw Error({{}, {}, "--size"},
              ".pts files do not record the frame size: give --size WxH or --image PATTERN");
}

int convert(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "size", "image"});
  if (a.positional().size() != 1)
    throw Error({{}, {}, "landmarks convert"}, std::string("give one input\n") + kUsage);
  const std::string in = a.positional()[0], out = a.require("out");
  // The inputs: the JSON track, or the .pts files on disk; the outputs: the JSON track, or a
  // .pts file per frame of the track. Checked before the first byte is written.
  if (is_json(in) && is_json(out)) check_outputs({in}, {out});
  LandmarkTrack track;
  std::vector<std::string> inputs;
  if (is_json(in)) {
    track = read_landmark_track(in);
    inputs = {in};
  } else {
    const FrameSequence pts(in);
    const auto [width, height] = frame_size(a);
    track = read_pts_sequence(pts, width, height);
    inputs = sequence_paths(pts, pts.discover());
  }
  std::vector<int> written;
  for (const LandmarkFrame& frame : track.frames)
    if (frame.points.cols() > 0) written.push_back(frame.frame);
  check_outputs(inputs, is_json(out) ? std::vector<std::string>{out}
                                     : sequence_paths(FrameSequence(out), written));
  if (is_json(out))
    write_landmark_track(out, track);
  else
    write_pts_sequence(FrameSequence(out), track);
  std::cerr << "converted " << track.frames.size() << " frames of " << track.point_count
            << " points: " << in << " -> " << out << "\n";
  return 0;
}

int run_landmarks(const std::vector<std::string>& args) {
  return run_subcommand("landmarks", kUsage, {{"convert", convert}}, args);
}

}  // namespace

Command landmarks_command() {
  return {"landmarks", "convert landmark tracks (.pts <-> JSON)", run_landmarks, kUsage};
}

}  // namespace mien::cli
