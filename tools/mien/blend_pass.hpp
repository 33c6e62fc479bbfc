// What `mien blend` does to each frame, shared with `mien edit`'s one pass, which renders each
// frame's flow in memory and blends it at once instead of writing it to a file and reading it
// back (issue 28, item 4).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mien/image/image.hpp"
#include "mien/stage/blend_stage.hpp"
#include "pipeline_jobs.hpp"

namespace mien::cli {

struct BlendPass {
  std::vector<int> frames;          // the frames to write
  std::map<int, double> source_of;  // t -> s(t), from the retime sidecar
  uint32_t retime_checksum = 0;     // of the retime sidecar, as flow files record it
};

// Reads the job's retime sidecar and checks every frame's inputs before any output is
// written: frame t and the source frames at s(t) exist and agree in windows and channels, no
// output is an input; with `flow_files`, the job's flow files too (present, the frame's
// display window, made from this retime for this frame). Warns of frames that show nothing.
BlendPass prepare_blend_pass(const BlendJob& job, bool flow_files);

// Frame t (`target`, read) edited with its flow image and written to the job's output.
// Returns the frame's seam measure.
double blend_and_write_frame(const BlendJob& job, const BlendPass& pass, BoundaryBlendStage& stage,
                             int t, const Image& target, const Image& face_flow);

// The frames' summary, added to from the threads that write them.
class BlendTally {
 public:
  void add(bool left_alone, double seam, int t);
  void print(const std::string& out, size_t frames) const;

 private:
  std::mutex mutex_;
  int left_alone_ = 0, worst_seam_frame_ = -1;
  double worst_seam_ = 0;
};

}  // namespace mien::cli
