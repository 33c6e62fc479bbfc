// A landmark track: per frame, the 68 (iBUG) or 66 (the paper's) facial points of one face
// in image coordinates (mien/image/image_coordinates.hpp), with optional per-point confidences.
// Frames may be missing; a frame whose face was lost has no points.
//
// Stored as one JSON file (schema "mien.landmarks", version 1; docs/formats.md) or as
// per-frame iBUG .pts files named by a frame pattern (shot.####.pts).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/image/frame_sequence.hpp"

namespace mien {

// The file's "schema" (docs/formats.md): what a writer checks before replacing a file.
inline constexpr const char* kLandmarkTrackSchema = "mien.landmarks";

// The pixel aspects a track or fit may state: anamorphic 2× and DV/phone 0.9-1.5 lie well
// inside; a value beyond is a wrong header or a typed-in mistake, not footage.
constexpr double kMinPixelAspect = 0.25;
constexpr double kMaxPixelAspect = 4.0;
// Throws mien::Error at `where` ("is A, outside the 0.25-4 a frame's pixel aspect lies in",
// then `why` if given) unless A lies in that range; NaN never does.
void require_valid_pixel_aspect(double aspect, const ErrorContext& where,
                                const std::string& why = "");

enum class TrackState { detected, tracked, lost };
const char* track_state_name(TrackState state);

struct LandmarkFrame {
  int frame = 0;
  Eigen::Matrix2Xd points;                    // 2 × point_count, or 2 × 0 when the face was lost
  std::optional<Eigen::VectorXd> confidence;  // per point in [0, 1]; absent: not given
  std::optional<double> face_confidence;      // the detector's or tracker's score for the face
  std::optional<TrackState> state;            // how the tracker got the points
};

// A track whose confidences were re-weighted (and some frames predicted again) from a joint
// fit of an earlier track (mien/track/fit_guided_track.hpp): which fit, which track it refined, and what
// it did. Optional "refined" object in the file (docs/formats.md).
struct TrackRefinement {
  FileReference fit;        // the fit sidecar whose residuals were used
  FileReference landmarks;  // the track that fit was made from, refined here
  double sigma_px = 0;      // the noise scale σ of c_fit = exp(-(r / 3σ)²)
  std::vector<int> repredicted;  // frames predicted again from the fit's box and kept
};

struct LandmarkTrack {
  int point_count = 68;  // 68 or 66
  int image_width = 0;   // of the full-resolution frame the coordinates refer to
  int image_height = 0;
  // Width / height of a frame pixel (the frames' PixelAspectRatio). The points stay in the
  // frame's own pixels whatever it is; consumers that need square units (the fit) multiply
  // x by it. Optional "pixel_aspect" in the file, written only when not 1.
  double pixel_aspect = 1;
  // Frames per second of the shot (the frames' framesPerSecond, or `mien track --fps`), for
  // the retime's limits in seconds; absent: unknown. Optional "frame_rate" in the file,
  // positive and finite, written only when known.
  std::optional<double> frame_rate;
  std::string source;                 // free text: tracker and model, or "pts" for imported files
  std::vector<LandmarkFrame> frames;  // ascending frame numbers, no repeats
  std::optional<TrackRefinement> refinement;  // set by the fit-guided refinement only

  // The record of a frame, or nullptr when the track has none.
  const LandmarkFrame* find(int frame) const;
};

// The index of the first point more than one frame size outside a width × height frame
// (x outside [−W, 2W] or y outside [−H, 2H]), or -1. Such points are not of this image size
// (a wrong --size for .pts files, another shot's track, image_size [1, 1]), and the readers
// refuse them (docs/reliability.md, "Implausible values").
Eigen::Index first_point_far_outside(const Eigen::Matrix2Xd& points, int width, int height);

// Throw mien::Error naming the file, the frame and the field on any fault: wrong schema
// or version, missing field, non-finite number, wrong point count, repeated or unordered
// frames, confidence outside [0, 1], a point more than one frame size outside the frame,
// a pixel aspect outside [kMinPixelAspect, kMaxPixelAspect], a frame rate that is not a
// positive finite number (the writer refuses the same, naming the field).
LandmarkTrack read_landmark_track(const std::string& path);
// The same from text in memory; `name` stands for the file in error messages.
LandmarkTrack parse_landmark_track(const std::string& text, const std::string& name);
void write_landmark_track(const std::string& path, const LandmarkTrack& track);  // atomic

// One .pts file ("version: 1", "n_points: N", "{", N lines "x y", "}"), 1-based
// coordinates converted to image coordinates.
Eigen::Matrix2Xd read_pts(const std::string& path);
Eigen::Matrix2Xd parse_pts(const std::string& text, const std::string& name);
void write_pts(const std::string& path, const Eigen::Matrix2Xd& points);  // atomic

// All frames of a .pts sequence found on disk; the image size must come from elsewhere
// (and a point more than one frame size outside it is refused, naming the file).
LandmarkTrack read_pts_sequence(const FrameSequence& sequence, int image_width, int image_height);
// One .pts per frame that has points; frames without points get no file. Holds the
// sequence's SequenceLock while it writes, so of two concurrent writers one complete run wins.
void write_pts_sequence(const FrameSequence& sequence, const LandmarkTrack& track);

}  // namespace mien
