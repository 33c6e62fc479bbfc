// `mien seq info PATTERN [RANGE]`: what a frame sequence holds on disk.
// `mien seq convert CLIP -o PATTERN [--frames FIRST-LAST]`: a video clip as EXR frames.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "clip_import.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "mien/image/sequence_lock.hpp"
#include "progress.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien seq info PATTERN [RANGE] [--pixels]\n"
    "  PATTERN  shot.####.exr, shot.%04d.exr or shot.@@@@.exr\n"
    "  RANGE    frames expected, e.g. 1001-1100: frames of it that are missing are listed\n"
    "  --pixels also read every frame's pixels: report truncated or corrupt pixel data and\n"
    "           NaN or infinite values (which mien's stages treat as black)\n"
    "       mien seq convert CLIP -o PATTERN [--frames FIRST-LAST]\n"
    "  CLIP     a video file ffmpeg reads (mp4, mov, webm, ...)\n"
    "  PATTERN  the EXR frames to write, e.g. clip.####.exr: frame n is the clip's n-th picture\n"
    "  --frames the pictures to convert (default: all). Colour as scripts/fetch-data.sh: the\n"
    "           stream's YCbCr matrix and range (untagged: BT.709 from 720 lines, else BT.601;\n"
    "           limited range), sRGB curve removed, linear half float, ZIP, alpha 1; the clip's\n"
    "           sample aspect ratio as PixelAspectRatio\n";

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

int info(const std::vector<std::string>& args) {
  const Arguments a(args, {}, {"pixels"});
  if (a.positional().empty() || a.positional().size() > 2)
    throw Error({{}, {}, "seq info"}, std::string("\n") + kUsage);
  const FrameSequence sequence(a.positional()[0]);
  const SequenceInfo info = inspect_sequence(sequence, a.has("pixels"));
  std::printf("sequence     %s\n", sequence.pattern().c_str());
  if (info.frames.empty())
    throw Error({sequence.pattern(), {}, {}}, "no frames on disk match this pattern");
  std::printf("frames       %zu found: %s\n", info.frames.size(),
              format_frame_range(info.frames).c_str());
  std::vector<std::string> gaps;
  for (const FrameGap& gap : info.gaps)
    gaps.push_back(gap.first == gap.last
                       ? std::to_string(gap.first)
                       : std::to_string(gap.first) + "-" + std::to_string(gap.last));
  std::printf("gaps         %s\n", gaps.empty() ? "none" : join(gaps).c_str());
  if (a.positional().size() == 2) {
    std::vector<int> missing;
    for (int frame : parse_frame_range(a.positional()[1]))
      if (!std::binary_search(info.frames.begin(), info.frames.end(), frame))
        missing.push_back(frame);
    std::printf("missing      %s (of %s)\n",
                missing.empty() ? "none" : format_frame_range(missing).c_str(),
                a.positional()[1].c_str());
  }
  const ImageHeader& h = info.first;
  std::printf("format       %s, %s\n", h.format.c_str(), pixel_type_name(h.pixel_type));
  std::printf("resolution   %d x %d (display window at %d,%d), pixel aspect %g\n",
              h.display_window.width, h.display_window.height, h.display_window.x,
              h.display_window.y, h.pixel_aspect);
  std::printf("data window  %d x %d at %d,%d%s\n", h.data_window.width, h.data_window.height,
              h.data_window.x, h.data_window.y,
              h.data_window == h.display_window ? " (the display window)" : "");
  std::printf("channels     %s\n", join(h.channels).c_str());
  if (h.frames_per_second)
    std::printf("frame rate   %s fps (framesPerSecond %d/%d)\n",
                format_frame_rate(h.frames_per_second->value()).c_str(),
                h.frames_per_second->numerator, h.frames_per_second->denominator);
  else
    std::printf("frame rate   not stated (mien track --fps R states it)\n");
  if (!info.differing_frames.empty())
    std::printf(
        "differ       frames %s have another resolution, channels or data window than frame %d\n",
        format_frame_range(info.differing_frames).c_str(), info.frames.front());
  if (a.has("pixels")) {
    std::vector<std::string> counts;
    for (const NonFiniteFrame& bad : info.non_finite)
      counts.push_back("frame " + std::to_string(bad.frame) + " (" + std::to_string(bad.values) +
                       " values)");
    std::printf("non-finite   %s\n", counts.empty() ? "none" : join(counts).c_str());
  }
  for (const std::string& problem : info.unreadable)
    std::printf("unreadable   %s\n", problem.c_str());
  // Unreadable frames fail the command; NaN and infinity are reported, not an error.
  return info.unreadable.empty() ? 0 : 1;
}

int convert(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "frames"});
  if (a.positional().size() != 1) throw Error({{}, {}, "seq convert"}, std::string("\n") + kUsage);
  const std::string clip = a.positional()[0];
  const FrameSequence out(a.require("out"));
  const ClipInfo info = probe_clip(clip);
  int first = 1, last = info.frame_count;
  if (a.has("frames")) {
    const std::vector<int> frames = parse_frame_range(a.get("frames", ""));
    first = frames.front(), last = frames.back();
    if (last - first + 1 != static_cast<int>(frames.size()))
      throw Error({{}, {}, "--frames"}, "expected one range FIRST-LAST, e.g. 1-300");
  }
  std::vector<int> frames;
  for (int f = first; f <= last && f <= info.frame_count; ++f) frames.push_back(f);
  check_outputs({clip}, sequence_paths(out, frames));
  std::printf("clip         %s: %s %d x %d, %d frames at %.3g frames/s, pixel aspect %g\n",
              clip.c_str(), info.codec.c_str(), info.width, info.height, info.frame_count,
              info.frame_rate, info.pixel_aspect);
  std::printf("colour       YCbCr %s (%s), %s range (%s), %d-bit R'G'B', sRGB curve removed\n",
              info.matrix.c_str(), info.matrix_tagged ? "from the stream" : "untagged: by size",
              info.range == "pc" ? "full" : "limited",
              info.range_tagged ? "from the stream" : "untagged: assumed", info.bits);
  const SequenceLock lock(out);  // of two runs writing these frames, one complete run wins
  ProgressBar bar("convert");
  convert_clip(clip, info, out, first, last, [&](const ProgressStep& step) {
    bar.update(step.done, step.total);
    return true;
  });
  bar.finish();
  if (info.frames_per_second)
    std::printf("wrote %s: frames %d-%d, framesPerSecond %d/%d\n", out.pattern().c_str(), first,
                last, info.frames_per_second->numerator, info.frames_per_second->denominator);
  else
    std::printf("wrote %s: frames %d-%d, no frame rate (the stream states none)\n",
                out.pattern().c_str(), first, last);
  return 0;
}

int run_seq(const std::vector<std::string>& args) {
  return run_subcommand("seq", kUsage, {{"info", info}, {"convert", convert}}, args);
}

}  // namespace

Command seq_command() {
  return {"seq", "describe a frame sequence on disk, or convert a video clip to one", run_seq, kUsage};
}

}  // namespace mien::cli
