#include "mien/landmark_tracker.hpp"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>
#include <dlib/revision.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/error.hpp"
#include "mien/image_coordinates.hpp"

namespace mien {
namespace {

using GrayImage = dlib::array2d<unsigned char>;

double srgb_encode(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// The rule for pixels that are NaN or infinite (docs/reliability.md): they count as black.
// A single one must not take the tracker down (std::clamp lets NaN through, and NaN as a
// table index is undefined); a frame full of them simply finds no face.
float finite_or_black(float value) { return std::isfinite(value) ? value : 0.0f; }

// Linear luminance -> 8-bit sRGB code, tabulated: one lookup per pixel keeps 1080p cheap.
const std::array<unsigned char, 65536>& srgb_table() {
  static const std::array<unsigned char, 65536> table = [] {
    std::array<unsigned char, 65536> t{};
    for (size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<unsigned char>(
          std::lround(255.0 * srgb_encode(static_cast<double>(i) / 65535.0)));
    return t;
  }();
  return table;
}

// The display window as 8-bit grey (Rec. 709 luma weights), pixels outside the data window black.
GrayImage to_gray(const Image& frame) {
  const Rect& display = frame.display_window;
  GrayImage gray(display.height, display.width);
  dlib::assign_all_pixels(gray, 0);
  const bool linear = encoding_of(frame) == PixelEncoding::linear;
  const int channels = frame.channel_count();
  const bool rgb = channels >= 3;
  const auto& table = srgb_table();
  for (int y = 0; y < frame.data_window.height; ++y) {
    const int gy = y + frame.data_window.y - display.y;
    if (gy < 0 || gy >= display.height) continue;
    for (int x = 0; x < frame.data_window.width; ++x) {
      const int gx = x + frame.data_window.x - display.x;
      if (gx < 0 || gx >= display.width) continue;
      const float* p =
          &frame.pixels[(static_cast<size_t>(y) * frame.data_window.width + x) * channels];
      const float luma = rgb ? 0.2126f * finite_or_black(p[0]) + 0.7152f * finite_or_black(p[1]) +
                                   0.0722f * finite_or_black(p[2])
                             : finite_or_black(p[0]);
      const float clamped = std::clamp(luma, 0.0f, 1.0f);
      gray[gy][gx] = linear ? table[static_cast<size_t>(clamped * 65535.0f + 0.5f)]
                            : static_cast<unsigned char>(std::lround(255.0f * clamped));
    }
  }
  return gray;
}

struct Box {  // image coordinates of the working image: x0, y0, x1, y1
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return std::max(0.0, width()) * std::max(0.0, height()); }
  Eigen::Vector2d centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
};

double overlap(const Box& a, const Box& b) {  // intersection over union
  const Box i{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
              std::min(a.y1, b.y1)};
  const double inter = i.width() > 0 && i.height() > 0 ? i.area() : 0.0;
  return inter / std::max(1e-9, a.area() + b.area() - inter);
}

Box box_of(const dlib::rectangle& r) {
  return {static_cast<double>(r.left()), static_cast<double>(r.top()), r.right() + 1.0,
          r.bottom() + 1.0};
}
dlib::rectangle rectangle_of(const Box& b) {
  return dlib::rectangle(std::lround(b.x0), std::lround(b.y0), std::lround(b.x1) - 1,
                         std::lround(b.y1) - 1);
}
Box bounds_of(const Eigen::Matrix2Xd& points) {
  const Eigen::Vector2d low = points.rowwise().minCoeff(), high = points.rowwise().maxCoeff();
  return {low.x(), low.y(), high.x(), high.y()};
}

}  // namespace

PixelEncoding encoding_of(const Image& image) {
  return image.file_pixel_type == PixelType::half || image.file_pixel_type == PixelType::float32
             ? PixelEncoding::linear
             : PixelEncoding::srgb;
}

struct LandmarkTracker::State {
  TrackerOptions options;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  // The followed face: its last landmarks (working-image coordinates) and how the
  // detector's box sat on the landmarks' bounds when it was last detected.
  std::optional<Eigen::Matrix2Xd> last_points;
  std::optional<Box> last_box;
  Eigen::Vector4d box_from_bounds{0, 0, 1,
                                  1};  // offset x, offset y (in widths/heights), scale w, scale h

  // The frame at the working scale (upsampled so that detection sees small faces).
  struct Working {
    GrayImage gray;
    int levels = 0;  // pyramid_up steps taken
  };

  Working prepare(const Image& frame) const {
    Working working;
    working.gray = to_gray(frame);
    const int min_side = options.detection_min_side;
    while (min_side > 0 && std::min(working.gray.nr(), working.gray.nc()) < min_side &&
           working.levels < 3) {
      dlib::pyramid_up(working.gray);
      ++working.levels;
    }
    return working;
  }

  Eigen::Matrix2Xd predict(const Working& working, const Box& box) {
    const dlib::full_object_detection shape = predictor(working.gray, rectangle_of(box));
    Eigen::Matrix2Xd points(2, shape.num_parts());
    for (unsigned long k = 0; k < shape.num_parts(); ++k)
      points.col(k) << shape.part(k).x() + 0.5,
          shape.part(k).y() + 0.5;  // working image coordinates
    return points;
  }

  Box box_from_points(const Eigen::Matrix2Xd& points) const {
    const Box b = bounds_of(points);
    const double x0 = b.x0 + box_from_bounds(0) * b.width(),
                 y0 = b.y0 + box_from_bounds(1) * b.height();
    return {x0, y0, x0 + box_from_bounds(2) * b.width(), y0 + box_from_bounds(3) * b.height()};
  }

  LandmarkFrame finish(const Working& working, const Eigen::Matrix2Xd& points, int frame_number,
                       TrackState state, double confidence) {
    last_points = points;
    last_box = bounds_of(points);
    LandmarkFrame out;
    out.frame = frame_number;
    out.state = state;
    out.face_confidence = confidence;
    out.points.resize(2, points.cols());
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      // Back from working image coordinates to the frame's (the pyramid maps pixel indices).
      const dlib::dpoint index(points(0, k) - 0.5, points(1, k) - 0.5);
      dlib::dpoint q = index;
      const dlib::pyramid_down<2> pyramid;
      for (int level = 0; level < working.levels; ++level) q = pyramid.point_down(q);
      out.points.col(k) = from_pixel_index({q.x(), q.y()});
    }
    return out;
  }

  LandmarkFrame lost(int frame_number) {
    last_points.reset();  // the next frame is detected; last_box still says where the face was
    LandmarkFrame out;
    out.frame = frame_number;
    out.state = TrackState::lost;
    out.face_confidence = 0.0;
    out.points.resize(2, 0);
    return out;
  }

  // Detection; `prefer` is the box (working coordinates) where the followed face was last
  // seen: the detection overlapping it most wins, else the one nearest it (the face moved
  // while lost). `threshold` is the detector's score threshold (0 is dlib's default).
  LandmarkFrame detect(const Working& working, int frame_number, const std::optional<Box>& prefer,
                       const std::optional<Eigen::Vector2d>& near_point, double threshold = 0.0) {
    std::vector<dlib::rect_detection> detections;
    detector(working.gray, detections, threshold);
    if (detections.empty()) return lost(frame_number);
    const dlib::rect_detection* chosen = nullptr;
    double best = -1e300;
    for (const auto& d : detections) {
      const Box b = box_of(d.rect);
      double score;
      if (prefer) {
        const double iou = overlap(b, *prefer);
        score = iou > 0 ? 1.0 + iou
                        : -(b.centre() - prefer->centre()).norm() / std::sqrt(prefer->area());
      } else if (near_point) {
        score = -(b.centre() - *near_point).norm();
      } else {
        score = b.area();
      }
      if (score > best) best = score, chosen = &d;
    }
    if (!chosen) return lost(frame_number);
    const Box detected = box_of(chosen->rect);
    const Eigen::Matrix2Xd points = predict(working, detected);
    const Box bounds = bounds_of(points);
    box_from_bounds << (detected.x0 - bounds.x0) / bounds.width(),
        (detected.y0 - bounds.y0) / bounds.height(), detected.width() / bounds.width(),
        detected.height() / bounds.height();
    // The detector's score (about -0.5 .. 3) mapped to [0, 1].
    const double confidence = 1.0 / (1.0 + std::exp(-2.0 * chosen->detection_confidence));
    return finish(working, points, frame_number, TrackState::detected, confidence);
  }
};

LandmarkTracker::LandmarkTracker(TrackerOptions options) : state_(std::make_unique<State>()) {
  state_->options = std::move(options);
  try {
    dlib::deserialize(state_->options.predictor_path) >> state_->predictor;
  } catch (const std::exception& error) {
    throw Error({state_->options.predictor_path, {}, {}},
                std::string("cannot read the dlib shape predictor: ") + error.what());
  }
  if (state_->predictor.num_parts() != 68)
    throw Error({state_->options.predictor_path, {}, {}},
                "the shape predictor places " + std::to_string(state_->predictor.num_parts()) +
                    " points; Mien needs the iBUG 68-point model");
}

LandmarkTracker::~LandmarkTracker() = default;
LandmarkTracker::LandmarkTracker(LandmarkTracker&&) noexcept = default;
LandmarkTracker& LandmarkTracker::operator=(LandmarkTracker&&) noexcept = default;

void LandmarkTracker::reset() {
  state_->last_points.reset();
  state_->last_box.reset();
}

LandmarkFrame LandmarkTracker::detect(const Image& frame, int frame_number,
                                      const std::optional<Eigen::Vector4d>& near_box) {
  const State::Working working = state_->prepare(frame);
  std::optional<Box> prefer;
  if (near_box) {
    const double s = std::pow(2.0, working.levels);
    prefer = Box{(*near_box)(0) * s, (*near_box)(1) * s, (*near_box)(2) * s, (*near_box)(3) * s};
  }
  // The caller says where the face is: accept weaker detections there (turned faces score
  // below dlib's default threshold; breakingbad's scores -0.18).
  return state_->detect(working, frame_number, prefer, {}, prefer ? -0.5 : 0.0);
}

LandmarkFrame LandmarkTracker::track(const Image& frame, int frame_number) {
  State& s = *state_;
  const State::Working working = s.prepare(frame);
  const double scale = std::pow(2.0, working.levels);
  const std::optional<Eigen::Vector2d> follow =
      s.options.follow_point ? std::optional<Eigen::Vector2d>(*s.options.follow_point * scale)
                             : std::nullopt;
  if (!s.last_points || s.options.detect_every_frame)
    return s.detect(working, frame_number, s.last_box, follow);

  // From the previous frame's box; then once more from the answer's own box, to measure
  // how well the predictor holds the face.
  const Eigen::Matrix2Xd first = s.predict(working, s.box_from_points(*s.last_points));
  const Box box = s.box_from_points(first);
  const Eigen::Matrix2Xd second = s.predict(working, box);
  const double shift = (second - first).colwise().norm().mean();
  const double size = std::sqrt(bounds_of(first).area());
  const double confidence = std::exp(-std::pow(shift / (0.04 * size), 2));
  if (confidence >= s.options.lost_confidence)
    return s.finish(working, second, frame_number, TrackState::tracked, confidence);
  return s.detect(working, frame_number, s.last_box, {});
}

LandmarkTrack track_sequence(const FrameSequence& sequence, const std::vector<int>& frames,
                             const TrackerOptions& options, const TrackProgress& progress) {
  LandmarkTracker tracker(options);
  LandmarkTrack track;
  track.point_count = 68;
  track.source = "dlib " + std::to_string(DLIB_MAJOR_VERSION) + "." +
                 std::to_string(DLIB_MINOR_VERSION) + " frontal_face_detector + shape_predictor " +
                 options.predictor_path;
  int done = 0;
  for (int frame_number : frames) {
    Image frame;
    try {
      frame = read_image(sequence.path(frame_number));
    } catch (const Error& error) {
      throw Error({error.context().file, frame_number, error.context().field}, error.message());
    }
    if (track.frames.empty()) {
      track.image_width = frame.display_window.width;
      track.image_height = frame.display_window.height;
    } else if (frame.display_window.width != track.image_width ||
               frame.display_window.height != track.image_height) {
      throw Error({sequence.path(frame_number), frame_number, "display window"},
                  "frame size differs from the sequence's first frame");
    }
    track.frames.push_back(tracker.track(frame, frame_number));
    ++done;
    if (progress && !progress(done, static_cast<int>(frames.size()))) break;
  }
  return track;
}

}  // namespace mien
