// Retime DTW (§4): the edit's target expressions β'_t, then the source position s(t) each
// output frame shows, as one retime sidecar. Two methods (docs/retime.md):
//   smooth (the default): s(t) = t wherever the expression flow from frame t reaches the
//     target (mien/edit/flow_reach.hpp); elsewhere a smooth motion through the shot's own expressions,
//     monotone with bounded speed and acceleration, at quarter-frame positions
//     (mien/edit/source_path.hpp), rendered between frames by optical-flow interpolation;
//   paper: the paper's dynamic time warping, whole source frames with holds and jumps (mien/edit/dtw.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mien/edit/dtw.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/flow_reach.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien {

// The map's limits as durations (docs/retime.md): converted to frames with the shot's frame
// rate, so that a 50 fps shot gets twice the frames a 25 fps one does. The defaults are the
// limits chosen on franck and cap12 at 25 fps (band 50, max_step 6, max_hold 11 frames).
struct RetimeLimitsInSeconds {
  double band = 2.0;       // how far from t the map may draw: band = round(2 s · fps)
  double max_jump = 0.24;  // largest step at once: max_step = round(0.24 s · fps), at least 1
  double max_hold = 0.48;  // longest a source frame shows: max_hold = round(0.48 s · fps) − 1
};

enum class RetimeMethod { smooth, paper };
const char* retime_method_name(RetimeMethod method);  // "smooth", "paper"
RetimeMethod parse_retime_method(const std::string& name);  // throws mien::Error on another name

// The smooth method's motion through the source: speeds in source frames per output frame
// (dimensionless, so the same at any rate), the acceleration per second (converted with the
// frame rate: 6.25 /s is a speed change of 0.25 per frame at 25 fps, so from normal speed to
// the fastest in 0.32 s). On the quarter-frame grid the acceleration is at least 0.25 per frame.
struct RetimeSpeedLimits {
  double min_speed = 0.25;         // a hold plays at a quarter of the shot's speed, never freezes
  double max_speed = 3;            // a peak crossing at most three times the shot's speed
  double max_acceleration = 6.25;  // change of speed per second
  // Cost per frame of playing at speed 0 or 2 (|speed − 1| times this), in whole named
  // expressions as the distance: the pace changes only where that buys a closer face.
  double speed_cost = 0.5;
};

struct RetimeOptions {
  RetimeOptions() = default;
  // The paper's DTW with its limits in frames, as given: `dtw`'s band, max_step and max_hold
  // become the *_frames below, which win over the durations whatever the frame rate (the
  // tests' and the trade-off bench's), and its bias the bias.
  RetimeOptions(const DtwOptions& dtw)  // NOLINT: a DtwOptions is enough
      : method(RetimeMethod::paper),
        bias(dtw.bias),
        band_frames(dtw.band),
        max_step_frames(dtw.max_step),
        max_hold_frames(dtw.max_hold) {}
  RetimeMethod method = RetimeMethod::smooth;
  RetimeSpeedLimits speed;  // the smooth method's
  FlowReachOptions reach;   // the smooth method's: where the flow from frame t suffices
  // Cost of being a whole band away from t, in β units (DtwOptions::bias; the smooth method's
  // too): the map prefers source frames near t (§5.4).
  double bias = 1;
  // Each limit is stated once: its duration here, converted at the frame rate, unless the
  // same limit is set in frames below (retime_limits()).
  RetimeLimitsInSeconds seconds;
  // A limit in frames: when set, it wins over its duration (`mien retime --max-hold N`).
  std::optional<int> band_frames, max_step_frames, max_hold_frames;
  // The shot's frames per second, overriding the fit's frame_rate (`--fps`, the host's rate
  // in the Retime DTW node when the fit states none). Neither: kAssumedFrameRate, and the
  // result says it was assumed.
  std::optional<double> frame_rate;
  // With magnitude edits of named components: DTW distances count the part of β − β' that lies
  // in the span of those components' expression deltas this many times (1: plain ‖β' − β‖),
  // so that the chosen faces match the edited expression first and the rest second
  // (docs/retime.md: on franck and cap12 smile edits it cuts the RMS of the retimed minus the
  // target strength to about 40 % of the plain distance's).
  double component_weight = 10;

  // Throws mien::Error naming the option: every described option in its range
  // (retime_option_table(), mien/edit/retime_option_table.hpp), the speeds and reach as the
  // source path and the flow's reach take them, a frame_rate positive and finite, and the
  // *_frames in DtwOptions' ranges.
  void validate() const;
};

// Where the frame rate a retime ran with came from.
enum class FrameRateSource { option, fit, assumed };
const char* frame_rate_source_name(FrameRateSource source);  // "option", "fit", "assumed"

// What a retime runs with: the frame rate, and the DTW options with the limits in frames.
struct RetimeLimits {
  double frame_rate = kAssumedFrameRate;
  FrameRateSource frame_rate_source = FrameRateSource::assumed;
  DtwOptions dtw;
  // The smooth method's acceleration in speed change per output frame (at least
  // 1 / kSubdivisions, the grid's finest).
  double max_acceleration_frames = 0.25;
  // For the user: the assumed rate (naming --fps), and limits that the conversion put beyond
  // the DTW's range (at 240 fps 0.48 s is 114 frames; the DTW holds at most 100), clamped.
  std::vector<std::string> warnings;
};
// The rate is options.frame_rate, else `fit_frame_rate`, else kAssumedFrameRate; each limit
// is its *_frames when set, else its duration in frames at that rate (a positive band at
// least 1 frame), clamped to DtwOptions' ranges. Throws as options.validate().
RetimeLimits retime_limits(const RetimeOptions& options, const std::optional<double>& fit_frame_rate);

// The sidecar's fit reference is left for the caller, who knows the file. The
// limits are retime_limits(options, fit.frame_rate); the sidecar's edit.dtw records them in
// frames with the frame rate and where it came from, and edit.retime the method and its
// settings, so that a rerun is exact.
// Frames whose landmarks were lost (pose_interpolated) are never source frames (dtw.excluded
// is set from the fit; the smooth method shows such a frame only as itself, where the flow
// reaches); the map is pinned to the shot's ends, so a lost first or last frame is refused
// with mien::Error naming it. `edited`, when given, receives the targets and the
// neutral frames the edits used.
RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const RetimeOptions& options = {}, EditedShot* edited = nullptr);

}  // namespace mien
