// 68-point facial landmarks through a frame sequence, with dlib: its frontal face detector
// (HOG) finds the face, its shape predictor (Kazemi & Sullivan 2014, the iBUG-300W model of
// libdlib-data) places the points. Detection runs on the first frame and whenever the track
// is lost; other frames start the predictor from the box the previous frame's points give,
// so most frames skip the detector.
//
// Confidence of a tracked frame: the predictor is run a second time from the box of its
// own first answer; a face it follows well barely moves (self-consistency), a drifting or
// vanished face moves a lot. confidence = exp(-(shift / (0.04 · face size))²); below
// `lost_confidence` the frame is detected afresh, and with no face found it is lost
// (confidence 0, no points).
//
// Frames whose pixels are not square (Image::pixel_aspect ≠ 1) are resampled horizontally
// to square pixels before detection and prediction (the detector and predictor were trained
// on square-pixel faces); the points are mapped back to the frame's own pixels.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mien/image/image.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien {

struct TrackerOptions {
  std::string predictor_path = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  // The detector finds faces from about 80 px across; frames whose shorter side is below
  // this are upsampled (×2 per step) for detection and prediction (which also halves the
  // predictor's integer rounding). 0 never upsamples. 360×288 franck becomes 720×576.
  int detection_min_side = 400;
  bool detect_every_frame = false;  // the baseline of the benchmark, and a fallback
  // The detector and predictor know faces up to about 20-30° of roll. With this on, a face
  // rolled by 20° or more (its eye line in the previous frame) is also predicted in a view
  // turned upright, the more self-consistent answer kept, and a frame where the upright
  // detector finds nothing is searched again turned by ±30° and ±60°. Off: the tracker as
  // it was before (the benchmark's comparison).
  bool roll_compensation = true;
  double lost_confidence = 0.3;
  // Which face to follow when the first frame holds several: nearest this point (image
  // coordinates), or else the largest.
  std::optional<Eigen::Vector2d> follow_point;
};

// How the frame's numbers encode colour: the detector and predictor were trained on
// display-referred 8-bit pictures, so linear frames are sRGB-encoded before use.
enum class PixelEncoding { linear, srgb };
// Half/float files are linear (EXR); 8/16-bit integer files are display-encoded.
PixelEncoding encoding_of(const Image& image);

class LandmarkTracker {
 public:
  // Loads the predictor; throws mien::Error naming the file when it cannot be read.
  explicit LandmarkTracker(TrackerOptions options = {});
  ~LandmarkTracker();
  LandmarkTracker(LandmarkTracker&&) noexcept;
  LandmarkTracker& operator=(LandmarkTracker&&) noexcept;

  // The next frame of the sequence (frames must come in order; a jump resets nothing, the
  // previous box is still the best guess). Never throws for a frame without a face.
  LandmarkFrame track(const Image& frame, int frame_number);
  // Predict `frame` afresh from the box that `guess` (68 points, frame coordinates, e.g. the
  // joint fit's projected landmarks) gives, as a tracked frame is predicted from the previous
  // frame's points (roll compensation included); the tracker then follows this answer.
  LandmarkFrame predict_from(const Image& frame, int frame_number, const Eigen::Matrix2Xd& guess);
  // Forget the followed face (the next frame is detected as a first frame).
  void reset();

  // Detect faces in a single picture and return the landmarks of the face whose box
  // (x0, y0, x1, y1, image coordinates) overlaps `near_box` most, accepting detector scores
  // down to -0.5 there; without a box, the tracker's usual choice at the usual threshold.
  LandmarkFrame detect(const Image& frame, int frame_number,
                       const std::optional<Eigen::Vector4d>& near_box = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The pixel aspect a track of `frame` states (docs/formats.md): the frame's, to six digits.
// Throws mien::Error naming file and frame when it lies outside [kMinPixelAspect,
// kMaxPixelAspect] (a zero, NaN or absurd PixelAspectRatio header).
double track_pixel_aspect(const Image& frame, const std::string& file, int frame_number);

// What a track made with these options records as its source: the dlib version, the detector
// and the predictor's path.
std::string tracker_description(const TrackerOptions& options);

// (track_sequence, a shot's frame files tracked: mien/stage/track_stage.hpp)
// (draw_landmarks, the review frames: mien/review/overlay.hpp)

}  // namespace mien
