#include "mien/track/landmark_tracker.hpp"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>
#include <dlib/revision.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/image_coordinates.hpp"
#include "track/rotated_view.hpp"
#include "track/square_pixels.hpp"

namespace mien {
namespace {

// From this roll on, a tracked face is also predicted in a view turned upright (below it the
// predictor copes: on franck turned by 20° compensation did not help, from 35° it did).
constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr double kUprightRoll = 20.0 * kDegree;

// The frames the tracker takes (docs/reliability.md). Below the shorter side no face is
// found; past the longer side (at the working scale, after upsampling) OpenCV's remap
// asserts (it indexes with 16-bit coordinates) and dlib's detector pyramid overran its
// buffer on a 16384 x 16 frame (upsampled to 131072 x 128).
constexpr int kMinTrackedSide = 32;
constexpr long kMaxWorkingSide = 16384;
// When the upright detector finds nothing: copies of the frame turned by these angles
// (the detector's own filters cover about ±30° of roll around each).
constexpr double kDetectionRolls[] = {30.0 * kDegree, -30.0 * kDegree, 60.0 * kDegree,
                                      -60.0 * kDegree};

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

double track_pixel_aspect(const Image& frame, const std::string& file, int frame_number) {
  const double aspect = frame.pixel_aspect;
  require_valid_pixel_aspect(aspect, {file, frame_number, "PixelAspectRatio"}, ": a wrong header");
  // The header holds a float (0.914 is 0.91399997...): six digits say it and read back alike.
  return std::round(aspect * 1e6) / 1e6;
}

PixelEncoding encoding_of(const Image& image) {
  return image.file_pixel_type == PixelType::half || image.file_pixel_type == PixelType::float32
             ? PixelEncoding::linear
             : PixelEncoding::srgb;
}

struct LandmarkTracker::State {
  TrackerOptions options;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  // The followed face: its last landmarks (working-image coordinates), their roll, and how
  // the detector's box sat on the landmarks' bounds when an upright face was last detected.
  std::optional<Eigen::Matrix2Xd> last_points;
  std::optional<Box> last_box;
  double last_roll = 0;
  // Offset x, offset y (in widths/heights), scale w, scale h. Before an upright face has been
  // detected, the placement measured on franck frame 1 (0.091, -0.146, 0.956, 1.033: the
  // box reaches above the eyebrows), so a face first found rolled still gets a usual box.
  Eigen::Vector4d box_from_bounds{0.09, -0.15, 0.96, 1.03};

  // The frame at the working scale: in square pixels (the detector and predictor know no
  // other), then upsampled so that detection sees small faces.
  struct Working {
    GrayImage gray;
    double x_scale = 1;  // square-pixel x per frame x (the frame's pixel aspect, rounded)
    int levels = 0;      // pyramid_up steps taken

    // Image coordinates of the frame -> working coordinates.
    Eigen::Vector2d from_frame(const Eigen::Vector2d& p) const {
      return Eigen::Vector2d(p.x() * x_scale, p.y()) * std::pow(2.0, levels);
    }
  };

  // How many times prepare() doubles a frame whose shorter side (in square pixels) is this,
  // so that detection sees small faces.
  int upsampling_levels(long shorter) const {
    int levels = 0;
    while (options.detection_min_side > 0 && (shorter << levels) < options.detection_min_side &&
           levels < 3)
      ++levels;
    return levels;
  }

  // Throws mien::Error naming the frame when its size is not one the tracker takes.
  void require_trackable(const Image& frame, int frame_number) const {
    const long width = std::max(1L, std::lround(frame.display_window.width * frame.pixel_aspect));
    const long height = frame.display_window.height;
    const long shorter = std::min(width, height), longer = std::max(width, height);
    const int levels = upsampling_levels(shorter);
    const std::string size = std::to_string(frame.display_window.width) + "x" +
                             std::to_string(frame.display_window.height);
    if (shorter < kMinTrackedSide)
      throw Error({{}, frame_number, {}},
                  "a " + size +
                      " frame is too small to track: the tracker takes frames whose "
                      "shorter side is at least " +
                      std::to_string(kMinTrackedSide) + " px");
    if ((longer << levels) > kMaxWorkingSide)
      throw Error({{}, frame_number, {}},
                  "a " + size + " frame is too long to track: with a shorter side of " +
                      std::to_string(shorter) + " px (upsampled x" + std::to_string(1 << levels) +
                      " to find faces) the tracker takes a longer side of at most " +
                      std::to_string(kMaxWorkingSide >> levels) + " px");
  }

  Working prepare(const Image& frame, int frame_number) const {
    require_trackable(frame, frame_number);
    Working working;
    working.gray = to_gray(frame);
    working.x_scale = resample_to_square_pixels(working.gray, frame.pixel_aspect);
    const int levels = upsampling_levels(std::min(working.gray.nr(), working.gray.nc()));
    for (; working.levels < levels; ++working.levels) dlib::pyramid_up(working.gray);
    return working;
  }

  bool compensates(double roll) const {
    return options.roll_compensation && std::abs(roll) >= kUprightRoll;
  }

  Eigen::Matrix2Xd predict(const GrayImage& gray, const Box& box) {
    const dlib::full_object_detection shape = predictor(gray, rectangle_of(box));
    Eigen::Matrix2Xd points(2, shape.num_parts());
    for (unsigned long k = 0; k < shape.num_parts(); ++k)
      points.col(k) << shape.part(k).x() + 0.5, shape.part(k).y() + 0.5;  // continuous
    return points;
  }

  Box box_from_points(const Eigen::Matrix2Xd& points) const {
    const Box b = bounds_of(points);
    const double x0 = b.x0 + box_from_bounds(0) * b.width(),
                 y0 = b.y0 + box_from_bounds(1) * b.height();
    return {x0, y0, x0 + box_from_bounds(2) * b.width(), y0 + box_from_bounds(3) * b.height()};
  }

  // The face around `guess` (working coordinates) seen upright: a square view turned by
  // `roll`, wide enough for the predictor's samples around the box.
  RotatedView face_view(const Working& working, const Eigen::Matrix2Xd& guess, double roll) const {
    RotatedView probe;
    probe.angle = roll;
    const Box upright = bounds_of(probe.to_view(guess));
    const int side = static_cast<int>(std::ceil(3.0 * std::max(upright.width(), upright.height())));
    return rotated_view(working.gray, guess.rowwise().mean(), roll, side, side);
  }

  // The predictor from the box of `guess` (working coordinates), then once more from the box
  // of its own answer: the second answer is the result, the mean shift between the two, in
  // units of 4 % of the face's size, its self-consistency exp(-shift²). `view` turns the
  // face upright first (nullptr: the working image as it is).
  struct Prediction {
    Eigen::Matrix2Xd points;  // working coordinates
    double confidence = 0;
  };
  Prediction predict_twice(const GrayImage& gray, const Eigen::Matrix2Xd& guess,
                           const RotatedView* view) {
    const Eigen::Matrix2Xd first =
        predict(gray, box_from_points(view ? view->to_view(guess) : guess));
    const Eigen::Matrix2Xd second = predict(gray, box_from_points(first));
    const double shift = (second - first).colwise().norm().mean();
    const double size = std::sqrt(bounds_of(first).area());
    return {view ? view->to_image(second) : second, std::exp(-std::pow(shift / (0.04 * size), 2))};
  }

  // A tracked frame: from the previous frame's points; for a rolled face also in a view
  // turned by its roll, keeping whichever answer holds better (the predictor copes with
  // some roll, and a face turned away as well as rolled can fare worse turned upright).
  Prediction predict_tracked(const Working& working) {
    Prediction best = predict_twice(working.gray, *last_points, nullptr);
    if (compensates(last_roll)) {
      const RotatedView view = face_view(working, *last_points, last_roll);
      Prediction turned = predict_twice(view.gray, *last_points, &view);
      if (turned.confidence > best.confidence) best = std::move(turned);
    }
    return best;
  }

  LandmarkFrame finish(const Working& working, const Eigen::Matrix2Xd& points, int frame_number,
                       TrackState state, double confidence) {
    last_points = points;
    last_box = bounds_of(points);
    last_roll = eye_line_angle(points);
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
      if (working.x_scale != 1) out.points(0, k) /= working.x_scale;  // square pixels -> frame's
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

  // The detection to follow; `prefer` is the box (working coordinates) where the followed
  // face was last seen: the detection overlapping it most wins, else the one nearest it
  // (the face moved while lost). `view` maps the detections' coordinates to the working
  // image's (for a turned copy of the frame).
  const dlib::rect_detection* choose(const std::vector<dlib::rect_detection>& detections,
                                     const RotatedView* view, const std::optional<Box>& prefer,
                                     const std::optional<Eigen::Vector2d>& near_point) const {
    const dlib::rect_detection* chosen = nullptr;
    double best = -1e300;
    for (const auto& d : detections) {
      Box b = box_of(d.rect);
      if (view) {  // the same size, centred where the turned box's centre falls
        const Eigen::Vector2d c = view->to_image(b.centre());
        b = {c.x() - 0.5 * b.width(), c.y() - 0.5 * b.height(), c.x() + 0.5 * b.width(),
             c.y() + 0.5 * b.height()};
      }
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
    return chosen;
  }

  // Detection: on the frame as it is, and when that finds nothing (roll compensation on), on
  // copies turned by kDetectionRolls, nearest the last roll first. `threshold` is the
  // detector's score threshold (0 is dlib's default).
  LandmarkFrame detect(const Working& working, int frame_number, const std::optional<Box>& prefer,
                       const std::optional<Eigen::Vector2d>& near_point, double threshold = 0.0) {
    std::vector<dlib::rect_detection> detections;
    detector(working.gray, detections, threshold);
    if (const dlib::rect_detection* chosen = choose(detections, nullptr, prefer, near_point)) {
      const Box detected = box_of(chosen->rect);
      const Eigen::Matrix2Xd points = predict(working.gray, detected);
      learn_box(detected, points);
      return finish(working, points, frame_number, TrackState::detected,
                    detection_confidence(*chosen));
    }
    if (!options.roll_compensation) return lost(frame_number);
    std::vector<double> rolls(std::begin(kDetectionRolls), std::end(kDetectionRolls));
    std::stable_sort(rolls.begin(), rolls.end(), [&](double a, double b) {
      return std::abs(a - last_roll) < std::abs(b - last_roll);
    });
    for (double roll : rolls) {
      const RotatedView view = rotated_whole(working.gray, roll);
      detector(view.gray, detections, threshold);
      const dlib::rect_detection* chosen = choose(detections, &view, prefer, near_point);
      if (!chosen) continue;
      const Box detected = box_of(chosen->rect);
      const Eigen::Matrix2Xd points = predict(view.gray, detected);
      learn_box(detected, points);
      return finish(working, view.to_image(points), frame_number, TrackState::detected,
                    detection_confidence(*chosen));
    }
    return lost(frame_number);
  }

  // Where the detector's box sits on the bounds of the points predicted from it. The
  // predictor's boxes are built from the bounds of upright points (turned by the roll when the
  // face is rolled, whose axis-aligned bounds are larger), so for a rolled face the relation
  // is taken in a frame turned by its roll about the box's centre: the detector's box keeps
  // its size and centre (it measures the face's scale, which rolling does not change).
  void learn_box(const Box& detected, const Eigen::Matrix2Xd& points) {
    const double roll = eye_line_angle(points);
    RotatedView upright;
    upright.angle = compensates(roll) ? roll : 0.0;
    upright.image_centre = upright.view_centre = detected.centre();
    const Box bounds = bounds_of(upright.to_view(points));
    box_from_bounds << (detected.x0 - bounds.x0) / bounds.width(),
        (detected.y0 - bounds.y0) / bounds.height(), detected.width() / bounds.width(),
        detected.height() / bounds.height();
  }

  // The detector's score (about -0.5 .. 3) mapped to [0, 1].
  static double detection_confidence(const dlib::rect_detection& detection) {
    return 1.0 / (1.0 + std::exp(-2.0 * detection.detection_confidence));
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
  state_->last_roll = 0;
}

LandmarkFrame LandmarkTracker::detect(const Image& frame, int frame_number,
                                      const std::optional<Eigen::Vector4d>& near_box) {
  const State::Working working = state_->prepare(frame, frame_number);
  std::optional<Box> prefer;
  if (near_box) {
    const Eigen::Vector2d low = working.from_frame(near_box->head<2>()),
                          high = working.from_frame(near_box->tail<2>());
    prefer = Box{low.x(), low.y(), high.x(), high.y()};
  }
  // The caller says where the face is: accept weaker detections there (turned faces score
  // below dlib's default threshold; breakingbad's scores -0.18).
  return state_->detect(working, frame_number, prefer, {}, prefer ? -0.5 : 0.0);
}

LandmarkFrame LandmarkTracker::track(const Image& frame, int frame_number) {
  State& s = *state_;
  const State::Working working = s.prepare(frame, frame_number);
  const std::optional<Eigen::Vector2d> follow =
      s.options.follow_point ? std::optional<Eigen::Vector2d>(working.from_frame(*s.options.follow_point))
                             : std::nullopt;
  if (!s.last_points || s.options.detect_every_frame)
    return s.detect(working, frame_number, s.last_box, follow);

  const State::Prediction tracked = s.predict_tracked(working);
  if (tracked.confidence >= s.options.lost_confidence)
    return s.finish(working, tracked.points, frame_number, TrackState::tracked, tracked.confidence);
  return s.detect(working, frame_number, s.last_box, {});
}

LandmarkFrame LandmarkTracker::predict_from(const Image& frame, int frame_number,
                                            const Eigen::Matrix2Xd& guess) {
  if (guess.cols() != 68)
    throw Error({{}, frame_number, "guess"}, "the predictor starts from 68 points, not " +
                                                 std::to_string(guess.cols()));
  State& s = *state_;
  const State::Working working = s.prepare(frame, frame_number);
  Eigen::Matrix2Xd points(2, guess.cols());
  for (Eigen::Index k = 0; k < guess.cols(); ++k) points.col(k) = working.from_frame(guess.col(k));
  s.last_points = points;
  s.last_roll = eye_line_angle(points);
  const State::Prediction p = s.predict_tracked(working);
  return s.finish(working, p.points, frame_number, TrackState::tracked, p.confidence);
}

std::string tracker_description(const TrackerOptions& options) {
  return "dlib " + std::to_string(DLIB_MAJOR_VERSION) + "." + std::to_string(DLIB_MINOR_VERSION) +
         " frontal_face_detector + shape_predictor " + options.predictor_path;
}

}  // namespace mien
