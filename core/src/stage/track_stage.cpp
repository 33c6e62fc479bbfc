#include "mien/stage/track_stage.hpp"

#include <algorithm>
#include <utility>

#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"

namespace mien {

TrackSummary summarize_track(const LandmarkTrack& track) {
  TrackSummary summary;
  std::vector<double> widths;
  for (const LandmarkFrame& frame : track.frames) {
    if (frame.state == TrackState::detected)
      ++summary.detected;
    else if (frame.state == TrackState::tracked)
      ++summary.tracked;
    else
      summary.lost.push_back(frame.frame);
    if (frame.points.cols() > 0)
      widths.push_back((frame.points.row(0).maxCoeff() - frame.points.row(0).minCoeff()) *
                       track.pixel_aspect);  // in the square pixels the predictor sees
  }
  std::sort(summary.lost.begin(), summary.lost.end());
  if (!widths.empty()) {
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    summary.median_face_width_px = widths[widths.size() / 2];
  }
  return summary;
}

TrackStage::TrackStage(const TrackerOptions& options, std::string source) : tracker_(options) {
  track_.point_count = 68;
  track_.source = std::move(source);
}

void TrackStage::add(const Image& frame, int number, const std::string& file,
                     const std::string& clip) {
  if (track_.frames.empty()) {
    track_.image_width = frame.display_window.width;
    track_.image_height = frame.display_window.height;
    track_.pixel_aspect = track_pixel_aspect(frame, file, number);
  } else if (frame.display_window.width != track_.image_width ||
             frame.display_window.height != track_.image_height) {
    throw Error({file, number, clip.empty() ? "display window" : clip},
                "frame size " + std::to_string(frame.display_window.width) + "x" +
                    std::to_string(frame.display_window.height) +
                    " differs from the first frame's (" + std::to_string(track_.image_width) + "x" +
                    std::to_string(track_.image_height) + "): one track is one shot");
  } else if (track_pixel_aspect(frame, file, number) != track_.pixel_aspect) {
    throw Error({file, number, clip.empty() ? "PixelAspectRatio" : clip},
                "pixel aspect " + std::to_string(frame.pixel_aspect) +
                    " differs from the sequence's first frame's " +
                    std::to_string(track_.pixel_aspect) + ": one track is one shot");
  }
  try {
    track_.frames.push_back(tracker_.track(frame, number));
  } catch (const Error& e) {  // the tracker names the frame; the file is known here
    if (!e.context().file.empty()) throw;
    throw Error({file, number, clip}, e.message());
  }
}

void require_a_face(const LandmarkTrack& track, const ErrorContext& where,
                    const std::string& consequence) {
  const TrackSummary summary = summarize_track(track);
  if (!track.frames.empty() && summary.lost.size() == track.frames.size())
    throw Error(where, "no face found in any of the " + std::to_string(summary.lost.size()) +
                           " frames (" + format_frame_range(summary.lost) + "); " + consequence);
}

LandmarkTrack track_sequence(const FrameSequence& sequence, const std::vector<int>& frames,
                             const TrackerOptions& options, const Progress& progress) {
  TrackStage stage(options, tracker_description(options));
  std::optional<double> frame_rate;
  int done = 0;
  std::optional<FrameRateRatio> first_rate;  // the first frame's framesPerSecond, if it has one
  for (int frame_number : frames) {
    Image frame;
    try {
      frame = read_image(sequence.path(frame_number));
    } catch (const Error& error) {
      throw Error({error.context().file, frame_number, error.context().field}, error.message());
    }
    if (frame.frames_per_second)
      require_valid_frame_rate(*frame.frames_per_second,
                               {sequence.path(frame_number), frame_number, "FramesPerSecond"});
    if (stage.track().frames.empty()) {
      first_rate = frame.frames_per_second;
      if (first_rate) frame_rate = first_rate->value();
    } else if (frame.frames_per_second != first_rate) {
      // A rate that changes (or appears, or goes) inside the range: frames of two clips.
      const auto said = [](const std::optional<FrameRateRatio>& rate) {
        return rate ? std::to_string(rate->numerator) + "/" + std::to_string(rate->denominator) +
                          " fps"
                    : std::string("none");
      };
      throw Error({sequence.path(frame_number), frame_number, "FramesPerSecond"},
                  "frame rate " + said(frame.frames_per_second) +
                      " differs from the first frame's (" + std::to_string(frames.front()) + ": " +
                      said(first_rate) + "): one track is one shot");
    }
    stage.add(frame, frame_number, sequence.path(frame_number));
    ++done;
    if (progress && !progress({done, static_cast<int>(frames.size()), {}})) break;
  }
  LandmarkTrack track = std::move(stage).take();
  track.frame_rate = frame_rate;
  return track;
}

}  // namespace mien
