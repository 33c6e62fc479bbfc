// `mien overlay --fit FIT.json SOURCE.####.exr RANGE -o review.####.png`: the fit of each
// frame drawn over the footage (draw_fit_overlay: the fitted mesh's camera-facing edges, each
// landmark's projected vertex joined to its tracked point, the contour matches of §3.1.2),
// optionally a region of the frame enlarged: the paper's Fig. 2 and Fig. 9.
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_file.hpp"
#include "mien/review/overlay.hpp"
#include "mien/review/zoomed_region.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "model_path.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien overlay --fit FIT.json SOURCE.####.exr RANGE -o REVIEW.####.png\n"
    "                    [--landmarks TRACK.json] [--model default|FILE] [--region X,Y,W,H] "
    "[--zoom 1]\n"
    "  --landmarks  the track the fit was made from (default: the file the fit names); without\n"
    "               it no residual lines are drawn\n"
    "  --region     the part of the frame to show, image pixels (default: the whole frame)\n"
    "  --zoom       that region enlarged N times (bicubic), so the mesh of a small face shows\n"
    "Each output frame (sRGB, 8-bit): the fitted mesh's edges facing the camera (grey), each\n"
    "landmark's fitted vertex (blue) joined to its tracked point (red: the residual), the\n"
    "contour landmarks' matched vertices (orange).\n";

Rect parse_region(const std::string& text) {
  int values[4];
  size_t start = 0;
  for (int k = 0; k < 4; ++k) {
    const size_t comma = text.find(',', start);
    if ((k < 3) != (comma != std::string::npos))
      throw Error({{}, {}, "--region"}, "'" + text + "' is not X,Y,W,H");
    values[k] = parse_int(text.substr(start, comma - start), "--region", 0, 1'000'000);
    start = comma + 1;
  }
  return {values[0], values[1], values[2], values[3]};
}

int run_overlay(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args, {"fit", "landmarks", "out", "model", "region", "zoom"});
  if (a.positional().size() != 2) throw Error({{}, {}, "overlay"}, std::string("\n") + kUsage);
  const std::string fit_path = a.require("fit");
  const FrameSequence source(a.positional()[0]);
  const std::vector<int> frames = parse_frame_range(a.positional()[1]);
  const FrameSequence out(a.require("out"));
  const int zoom = a.get_int("zoom", 1, 1, 16);
  const bool whole_frame = !a.has("region");
  const Rect region = whole_frame ? Rect{} : parse_region(a.get("region", ""));
  const std::string model_path = resolve_model_path(a.get("model", "default"));

  const FitSidecar fit = read_fit_sidecar(fit_path);
  // The fit's own record is followed only to the bytes it recorded (a sidecar's path is not
  // the user's word; mien/base/provenance.hpp).
  const std::string track_path =
      a.has("landmarks")
          ? a.get("landmarks", "")
          : locate_verified_reference(fit.landmarks, fit_path, "landmarks",
                                      "the track it was fitted to", "give it with --landmarks");
  std::vector<std::string> inputs = sequence_paths(source, frames);
  for (const std::string& path : {fit_path, model_path, track_path}) inputs.push_back(path);
  check_outputs(inputs, sequence_paths(out, frames));
  const FaceModel model = read_face_model(model_path);
  check_fit_matches_model(fit, model, fit_path);
  const LandmarkTrack track = read_landmark_track(track_path);
  for (const int t : frames)
    if (!fit.find(t))
      throw Error({fit_path, t, {}}, "no such frame in the fit (frames " +
                                         std::to_string(fit.first_frame) + "-" +
                                         std::to_string(fit.last_frame) + ")");

  for (const int t : frames) {
    const Image frame = read_image(source.path(t));
    const Rect shown = whole_frame ? window_in_image_coordinates(frame) : region;
    ZoomedRegion zoomed = [&] {
      try {
        return zoom_region(frame, shown, zoom);
      } catch (const Error& error) {
        throw Error({source.path(t), t, "--region"}, error.message());
      }
    }();
    // Drawn over the linear pixels (colours are linear, as in the Fit Face node), then encoded.
    const ImageView view = zoomed.view();
    draw_fit_overlay(view, view.bounds, model, fit, *fit.find(t), track.find(t), track.point_count,
                     OverlayTransform{static_cast<double>(zoom), static_cast<double>(zoom)});
    write_image(out.path(t), display_encoded(zoomed.image));
  }
  std::printf("wrote %s: %zu frames\n", out.pattern().c_str(), frames.size());
  return 0;
}

}  // namespace

Command overlay_command() {
  return {"overlay", "the fit of each frame drawn over the footage (mesh, landmarks, contours)",
          run_overlay, kUsage};
}

}  // namespace mien::cli
