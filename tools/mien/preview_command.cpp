// `mien preview SOURCE.####.exr EDITED.####.exr --fit F --retime R --flow FLOW.####.exr -o DIR`:
// `mien edit`'s previews of an edit made stage by stage (retime, flow, blend): the section's
// contact sheet, the twelve frames where the source position moves fastest, the movie.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "edit_review.hpp"
#include "mien/base/error.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien preview SOURCE.####.exr EDITED.####.exr --fit FIT.json --retime RETIME.json\n"
    "                    --flow FLOW.####.exr -o FOLDER\n"
    "Writes FOLDER/contact_sheet.png (six frames across the edited section, its peak among them),\n"
    "FOLDER/fastest.png (twelve consecutive frames of the face where the source position moves\n"
    "fastest) and, when ffmpeg is present, FOLDER/before_after.mp4 (the section and a second\n"
    "either side), over the retime's frames.\n";

int run_preview(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args, {"fit", "retime", "flow", "out"});
  if (a.positional().size() != 2) throw Error({{}, {}, "preview"}, std::string("\n") + kUsage);
  const std::string retime_path = a.require("retime");
  std::vector<int> frames;
  for (const RetimeFrame& frame : read_retime_sidecar(retime_path).frames)
    frames.push_back(frame.frame);
  std::filesystem::create_directories(a.require("out"));
  FaceBoxes faces;
  faces.flow = FrameSequence(a.require("flow"));  // read for the frames the sheet shows
  write_edit_previews(FrameSequence(a.positional()[0]), FrameSequence(a.positional()[1]), faces,
                      a.require("fit"), retime_path, frames, a.require("out"));
  return 0;
}

}  // namespace

Command preview_command() {
  return {"preview",
          "before/after previews of an edit: the section, where it moves fastest, a movie",
          run_preview, kUsage};
}

}  // namespace mien::cli
