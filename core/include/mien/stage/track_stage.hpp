// The track stage as `mien track` and the Track Landmarks node run it: the frames of one shot
// in, one at a time and in order (read from files by the command line, handed over by the
// host to the node), the landmark track out with its summary. Both front ends then apply the
// same rules: frames of another size or pixel aspect are another shot and refused; a track
// in which no frame shows a face is refused as a whole (every later stage would refuse it),
// so nothing is written; some lost frames are a warning naming them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/base/progress.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace mien {

struct TrackSummary {
  int detected = 0;
  int tracked = 0;        // followed from the frame before
  std::vector<int> lost;  // the frames without a face, ascending
  // The median over the frames with a face of its width (the points' x extent), in the square
  // pixels the predictor sees; 0 when no frame has one.
  double median_face_width_px = 0;
};
TrackSummary summarize_track(const LandmarkTrack& track);

// The face width below which the points are coarse: dlib's detector scans 80 px windows, and
// the predictor was trained on faces at least that size; smaller faces are upsampled, which
// adds no detail.
constexpr double kSmallestTrackedFaceWidth = 80.0;

// The rule both front ends apply before writing a track: some frame must show a face.
// Otherwise throws mien::Error for `where` (the shot, or the file not written): "no face found
// in any of the N frames (RANGE); " + `consequence`. An empty track passes.
void require_a_face(const LandmarkTrack& track, const ErrorContext& where,
                    const std::string& consequence);

class TrackStage {
 public:
  // Loads the predictor (throws mien::Error naming it when it cannot be read). `source` is the
  // track's `source` text (which tracker, which predictor).
  TrackStage(const TrackerOptions& options, std::string source);

  // Tracks frame `number` after the frames added before it. Throws mien::Error naming `file`
  // and the frame when its size or pixel aspect differs from the first frame's, or its pixel
  // aspect is out of range; `clip` names a host's input instead of a file's header field.
  void add(const Image& frame, int number, const std::string& file, const std::string& clip = {});

  const LandmarkTrack& track() const { return track_; }

  LandmarkTrack take() && { return std::move(track_); }

 private:
  LandmarkTracker tracker_;
  LandmarkTrack track_;
};

// Tracks `frames` of `sequence` in order, through a TrackStage (its rules of one shot apply;
// the caller applies require_a_face). Throws mien::Error for unreadable frames (naming file and
// frame); `progress` counts frames, and cancelled the track holds the frames tracked so far. The
// track's frame_rate is the frames' framesPerSecond, absent when they state none; a rate that is
// not positive, or that differs from the first frame's (present in one frame, absent in another
// included), is refused naming the frame.
LandmarkTrack track_sequence(const FrameSequence& sequence, const std::vector<int>& frames,
                             const TrackerOptions& options, const Progress& progress = {});

}  // namespace mien
