// `mien seq info PATTERN [RANGE]`: what a frame sequence holds on disk.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/error.hpp"
#include "mien/frame_sequence.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien seq info PATTERN [RANGE] [--pixels]\n"
    "  PATTERN  shot.####.exr, shot.%04d.exr or shot.@@@@.exr\n"
    "  RANGE    frames expected, e.g. 1001-1100: frames of it that are missing are listed\n"
    "  --pixels also read every frame's pixels: report truncated or corrupt pixel data and\n"
    "           NaN or infinite values (which mien's stages treat as black)\n";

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

int run_seq(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "info") return info({args.begin() + 1, args.end()});
  throw Error({{}, {}, "seq"}, "unknown subcommand '" + args[0] + "'\n" + kUsage);
}

}  // namespace

Command seq_command() { return {"seq", "describe a frame sequence on disk", run_seq}; }

}  // namespace mien::cli
