// The pipeline's commands as typed jobs: what `mien track`, `fit`, `retime`, `flow` and
// `blend` parse their arguments into, and what `mien edit` builds directly, with no argument
// strings between the stages. Each run_*_job does what its command does after parsing: checks
// its inputs and outputs (no output may be an input), calls the core stage, writes its files
// atomically and prints its summary. Every value has been checked when the job is built (a
// command's parser, or `mien edit`'s, which reads the same flags); the runners check the files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime.hpp"
#include "mien/fit/fit.hpp"
#include "mien/fit/smoothing.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace mien::cli {

// `mien track`: the frames' landmarks, or (refine_with) a fit's track refined with it.
struct TrackJob {
  std::string source;       // the frames' pattern
  std::vector<int> frames;  // ascending, on disk
  std::string out;          // the landmark track
  std::optional<double> fps;
  TrackerOptions tracker;
  std::optional<std::string> overlay;      // review frames' pattern
  int threads = 1;                         // overlay frames written at once
  std::optional<std::string> refine_with;  // a fit of the track: refine it
  std::string landmarks;                   // with refine_with: the track (empty: the fit's own)
  std::string model = "default";           // with refine_with
};
void run_track_job(const TrackJob& job);

// `mien fit`: the joint fit of a track.
struct FitJob {
  std::string landmarks, out;
  std::string model = "default";
  FitOptions options;
  SmoothingMode smoothing = SmoothingMode::given;
  std::optional<double> fps;
  std::optional<std::string> plot;
  bool quiet = false;
};
void run_fit_job(const FitJob& job);

// `mien retime`: the edit's target expressions and the source position per frame.
struct RetimeJob {
  std::string fit, out;
  std::string model = "default";
  std::optional<EditSpec> edit;  // from flags (--alpha ...); else read from edit_file
  std::string edit_file;
  RetimeOptions options;
  std::optional<std::string> plot;
};
void run_retime_job(const RetimeJob& job);

// `mien flow`: the expression flow images of the retimed frames.
struct FlowJob {
  std::string fit, retime;
  std::string model = "default";
  std::string source, out;                 // patterns
  std::optional<std::vector<int>> frames;  // default: every frame of the retime
  ExpressionFlowOptions options;
  int threads = 1;
};
void run_flow_job(const FlowJob& job);

// `mien blend`: the edited frames.
struct BlendJob {
  std::string source, retime, flow, out;   // patterns, and the retime sidecar
  std::optional<std::vector<int>> frames;  // default: every frame of the retime
  BoundaryBlendOptions options;
  int threads = 1;
  // Take the output pattern's lock (refusing a run that holds it) once the inputs are checked;
  // off for a caller that holds it already (mien edit, for its whole run).
  bool lock_output = true;
};
void run_blend_job(const BlendJob& job);

}  // namespace mien::cli
