#include "mien/sidecar/landmark_track.hpp"

#include "base/json_fields.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/image/frame_rate.hpp"

namespace mien {
namespace {

using json_fields::Fields;
using json_fields::Json;

constexpr const char* kSchema = kLandmarkTrackSchema;
constexpr int kVersion = 1;

}  // namespace

void require_valid_pixel_aspect(double aspect, const ErrorContext& where, const std::string& why) {
  if (!(aspect >= kMinPixelAspect && aspect <= kMaxPixelAspect))
    throw Error(where, "is " + std::to_string(aspect) +
                           ", outside the 0.25-4 a frame's pixel aspect lies in" + why);
}

namespace {

TrackState parse_state(const std::string& text, const Fields& fields, const std::string& path) {
  if (text == "detected") return TrackState::detected;
  if (text == "tracked") return TrackState::tracked;
  if (text == "lost") return TrackState::lost;
  fields.fail(path, "'" + text + "' is not one of detected, tracked, lost");
}

std::string far_outside_message(const Eigen::Vector2d& point, const LandmarkTrack& track) {
  return "(" + std::to_string(point.x()) + ", " + std::to_string(point.y()) +
         ") lies more than one frame size outside the " + std::to_string(track.image_width) + "x" +
         std::to_string(track.image_height) +
         " frame of image_size: the landmarks are not of this image size";
}

LandmarkFrame parse_frame(const Json& record, const LandmarkTrack& track, const Fields& file_fields,
                          size_t index) {
  const std::string path = Fields::index("frames", index);
  LandmarkFrame frame;
  frame.frame = file_fields.integer(record, "frame", path);
  const Fields fields = file_fields.at_frame(frame.frame);
  if (fields.has(record, "state"))
    frame.state = parse_state(fields.text(record, "state", path), fields, path + ".state");
  if (fields.has(record, "face_confidence")) {
    frame.face_confidence = fields.number(record, "face_confidence", path);
    if (*frame.face_confidence < 0 || *frame.face_confidence > 1)
      fields.fail(path + ".face_confidence", "must lie in [0, 1]");
  }

  const bool lost = frame.state == TrackState::lost;
  if (lost) {
    if (fields.has(record, "points") || fields.has(record, "confidence"))
      fields.fail(path, "a lost frame carries no points or confidence");
    frame.points.resize(2, 0);
    return frame;
  }
  const Json& points = fields.array(record, "points", path);
  if (static_cast<int>(points.size()) != track.point_count)
    fields.fail(path + ".points", "has " + std::to_string(points.size()) +
                                      " points, the track has " +
                                      std::to_string(track.point_count) + " per frame");
  frame.points.resize(2, track.point_count);
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string point_path = Fields::index(path + ".points", k);
    if (!points[k].is_array() || points[k].size() != 2) fields.fail(point_path, "expected [x, y]");
    frame.points(0, k) = fields.number(points[k][0], point_path + "[0]");
    frame.points(1, k) = fields.number(points[k][1], point_path + "[1]");
  }
  const Eigen::Index far =
      first_point_far_outside(frame.points, track.image_width, track.image_height);
  if (far >= 0)
    fields.fail(Fields::index(path + ".points", static_cast<size_t>(far)),
                far_outside_message(frame.points.col(far), track));
  if (fields.has(record, "confidence")) {
    frame.confidence = fields.vector(record, "confidence", path, track.point_count);
    for (int k = 0; k < track.point_count; ++k)
      if ((*frame.confidence)(k) < 0 || (*frame.confidence)(k) > 1)
        fields.fail(Fields::index(path + ".confidence", k), "must lie in [0, 1]");
  }
  return frame;
}

FileReference parse_reference(const Json& refined, const std::string& key, const Fields& fields,
                              const std::string& path) {
  const std::string where = "refined." + key;
  const Json& object = fields.member(refined, key, "refined");
  if (!object.is_object()) fields.fail(where, "expected an object");
  return {fields.text(object, "file", where),
          parse_hex32(fields.text(object, "checksum", where), path, where + ".checksum")};
}

TrackRefinement parse_refinement(const Json& root, const Fields& fields, const std::string& path) {
  const Json& refined = fields.member(root, "refined", "");
  if (!refined.is_object()) fields.fail("refined", "expected an object");
  TrackRefinement r;
  r.fit = parse_reference(refined, "fit", fields, path);
  r.landmarks = parse_reference(refined, "landmarks", fields, path);
  r.sigma_px = fields.number(refined, "sigma_px", "refined");
  if (!(r.sigma_px > 0)) fields.fail("refined.sigma_px", "must be positive");
  const Json& repredicted = fields.array(refined, "repredicted", "refined");
  for (size_t i = 0; i < repredicted.size(); ++i)
    r.repredicted.push_back(fields.integer(repredicted[i], Fields::index("refined.repredicted", i)));
  return r;
}

}  // namespace

const char* track_state_name(TrackState state) {
  switch (state) {
    case TrackState::detected:
      return "detected";
    case TrackState::tracked:
      return "tracked";
    case TrackState::lost:
      break;
  }
  return "lost";
}

Eigen::Index first_point_far_outside(const Eigen::Matrix2Xd& points, int width, int height) {
  const double w = width, h = height;
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    const double x = points(0, k), y = points(1, k);
    if (x < -w || x > 2 * w || y < -h || y > 2 * h) return k;
  }
  return -1;
}

const LandmarkFrame* LandmarkTrack::find(int frame) const {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame,
                                   [](const LandmarkFrame& f, int n) { return f.frame < n; });
  return it != frames.end() && it->frame == frame ? &*it : nullptr;
}

LandmarkTrack read_landmark_track(const std::string& path) {
  return parse_landmark_track(read_text_file(path), path);
}

LandmarkTrack parse_landmark_track(const std::string& text, const std::string& path) {
  const Json root = json_fields::parse_text(text, path);
  const Fields fields(path);
  fields.expect_schema(root, kSchema, kVersion);
  LandmarkTrack track;
  track.point_count = fields.integer(root, "point_count", "");
  if (track.point_count != 68 && track.point_count != 66)
    fields.fail("point_count", "must be 68 or 66");
  const std::vector<int> size = fields.integers(root, "image_size", "", 2);
  if (size[0] < 1 || size[1] < 1 || size[0] > 1'000'000 || size[1] > 1'000'000)
    fields.fail("image_size", "must be two whole numbers from 1 to 1000000 [width, height]");
  track.image_width = size[0];
  track.image_height = size[1];
  if (fields.has(root, "pixel_aspect")) {
    track.pixel_aspect = fields.number(root, "pixel_aspect", "");
    require_valid_pixel_aspect(track.pixel_aspect, {path, {}, "pixel_aspect"});
  }
  if (fields.has(root, "frame_rate")) {
    track.frame_rate = fields.number(root, "frame_rate", "");
    require_valid_frame_rate(*track.frame_rate, {path, {}, "frame_rate"});
  }
  track.source = fields.text(root, "source", "");
  if (fields.has(root, "refined")) track.refinement = parse_refinement(root, fields, path);
  const Json& frames = fields.array(root, "frames", "");
  for (size_t i = 0; i < frames.size(); ++i) {
    LandmarkFrame frame = parse_frame(frames[i], track, fields, i);
    if (!track.frames.empty() && frame.frame <= track.frames.back().frame)
      fields.at_frame(frame.frame)
          .fail(Fields::index("frames", i) + ".frame",
                frame.frame == track.frames.back().frame ? "appears twice"
                                                         : "is out of order (frames must ascend)");
    track.frames.push_back(std::move(frame));
  }
  return track;
}

void write_landmark_track(const std::string& path, const LandmarkTrack& track) {
  require_valid_pixel_aspect(track.pixel_aspect, {path, {}, "pixel_aspect"});
  if (track.frame_rate) require_valid_frame_rate(*track.frame_rate, {path, {}, "frame_rate"});
  Json frames = Json::array();
  for (const LandmarkFrame& frame : track.frames) {
    Json record = {{"frame", frame.frame}};
    if (frame.state) record["state"] = track_state_name(*frame.state);
    if (frame.face_confidence) record["face_confidence"] = *frame.face_confidence;
    if (frame.state != TrackState::lost) {
      if (frame.points.cols() != track.point_count)
        throw Error({path, frame.frame, "points"}, "has " + std::to_string(frame.points.cols()) +
                                                       " points, the track has " +
                                                       std::to_string(track.point_count));
      if (!frame.points.allFinite())
        throw Error({path, frame.frame, "points"}, "holds a NaN or infinite coordinate");
      if (frame.confidence && !frame.confidence->allFinite())
        throw Error({path, frame.frame, "confidence"}, "holds a NaN or infinite value");
      Json points = Json::array();
      for (Eigen::Index k = 0; k < frame.points.cols(); ++k)
        points.push_back({frame.points(0, k), frame.points(1, k)});
      record["points"] = points;
      if (frame.confidence) record["confidence"] = json_fields::vector_json(*frame.confidence);
    }
    frames.push_back(record);
  }
  Json root = {{"schema", kSchema},
               {"version", kVersion},
               {"point_count", track.point_count},
               {"image_size", {track.image_width, track.image_height}},
               {"source", track.source},
               {"frames", frames}};
  // Square pixels write nothing: the files of square-pixel shots stay byte for byte as before.
  if (track.pixel_aspect != 1) root["pixel_aspect"] = track.pixel_aspect;
  if (const auto& r = track.refinement)
    root["refined"] = {{"fit", {{"file", r->fit.path}, {"checksum", hex32(r->fit.checksum)}}},
                       {"landmarks",
                        {{"file", r->landmarks.path}, {"checksum", hex32(r->landmarks.checksum)}}},
                       {"sigma_px", r->sigma_px},
                       {"repredicted", r->repredicted}};
  // Unknown writes nothing, as before the field existed.
  if (track.frame_rate) root["frame_rate"] = *track.frame_rate;
  write_file_atomic(path, root.dump(1) + "\n");
}

}  // namespace mien
