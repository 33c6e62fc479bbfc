// iBUG .pts landmark files (the 300-W / Multi-PIE annotation format).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/image/image_coordinates.hpp"
#include "mien/image/sequence_lock.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien {
namespace {

// The next line that is not blank, with surrounding spaces removed; false at the end.
bool next_line(std::istream& in, std::string& line, int& number) {
  while (std::getline(in, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    return true;
  }
  return false;
}

// A .pts file holds 68 or 66 points; far more is not a landmark file (and sizes the
// allocation before the points are read).
constexpr int kMaxPtsPoints = 100000;

// N of "n_points: N": plain decimal digits, 1 to kMaxPtsPoints, nothing before or after
// but spaces; -1 otherwise. sscanf's %d took a sign, skipped any leading space and wrapped
// on overflow ("n_points: 4294967364" read as 68).
int point_count(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos || text[first] < '1' || text[first] > '9') return -1;
  const char* begin = text.data() + first;
  const char* end = text.data() + text.size();
  int count = 0;
  const auto [after, error] = std::from_chars(begin, end, count);
  if (error != std::errc() || after != end || count > kMaxPtsPoints) return -1;
  return count;
}

}  // namespace

Eigen::Matrix2Xd read_pts(const std::string& path) { return parse_pts(read_text_file(path), path); }

Eigen::Matrix2Xd parse_pts(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& message) -> void {
    throw Error({path, {}, "line " + std::to_string(number)}, message);
  };
  if (!next_line(in, line, number) || line != "version: 1") fail("expected 'version: 1'");
  if (!next_line(in, line, number) || line.rfind("n_points:", 0) != 0)
    fail("expected 'n_points: N'");
  const int count = point_count(line.substr(std::strlen("n_points:")));
  if (count < 0)
    fail("expected 'n_points: N' with N a whole number from 1 to " + std::to_string(kMaxPtsPoints) +
         " in plain digits, not '" + line.substr(0, 40) + "'");
  if (!next_line(in, line, number) || line != "{") fail("expected '{'");
  Eigen::Matrix2Xd points(2, count);
  for (int k = 0; k < count; ++k) {
    if (!next_line(in, line, number))
      fail("file ends after " + std::to_string(k) + " of " + std::to_string(count) + " points");
    if (line == "}")
      fail("'}' after " + std::to_string(k) + " of " + std::to_string(count) + " points");
    // strtod, not a stream: it reads "nan" and "inf" too, so they get their own message.
    char* end = nullptr;
    const double x = std::strtod(line.c_str(), &end);
    const char* after_x = end;
    const double y = std::strtod(after_x, &end);
    while (*end == ' ' || *end == '\t') ++end;
    if (after_x == line.c_str() || end == after_x || *end != '\0')
      fail("expected two numbers 'x y'");
    if (!std::isfinite(x) || !std::isfinite(y)) fail("coordinate is not finite");
    points.col(k) = from_pts_coordinates({x, y});
  }
  if (!next_line(in, line, number) || line != "}")
    fail("expected '}' after " + std::to_string(count) + " points");
  if (next_line(in, line, number)) fail("unexpected text after '}'");
  return points;
}

void write_pts(const std::string& path, const Eigen::Matrix2Xd& points) {
  if (!points.allFinite()) throw Error({path, {}, "points"}, "holds a NaN or infinite coordinate");
  std::ostringstream out;
  out << "version: 1\nn_points: " << points.cols() << "\n{\n";
  char line[96];
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    const Eigen::Vector2d p = to_pts_coordinates(points.col(k));
    // %.17g: the shortest text that reads back to the same double in every case.
    std::snprintf(line, sizeof line, "%.17g %.17g\n", p.x(), p.y());
    out << line;
  }
  out << "}\n";
  write_file_atomic(path, out.str());
}

LandmarkTrack read_pts_sequence(const FrameSequence& sequence, int image_width, int image_height) {
  LandmarkTrack track;
  track.image_width = image_width;
  track.image_height = image_height;
  track.source = "pts:" + sequence.pattern();
  const std::vector<int> frames = sequence.discover();
  if (frames.empty()) throw Error({sequence.pattern(), {}, {}}, "no .pts files match this pattern");
  for (int frame : frames) {
    LandmarkFrame record;
    record.frame = frame;
    try {
      record.points = read_pts(sequence.path(frame));
    } catch (const Error& error) {
      throw Error({error.context().file, frame, error.context().field}, error.message());
    }
    const Eigen::Index far = first_point_far_outside(record.points, image_width, image_height);
    if (far >= 0) {
      // As the file writes it: 1-based point number and coordinates.
      const Eigen::Vector2d p = to_pts_coordinates(record.points.col(far));
      throw Error({sequence.path(frame), frame, "point " + std::to_string(far + 1)},
                  "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                      ") lies more than one frame size outside the " + std::to_string(image_width) +
                      "x" + std::to_string(image_height) +
                      " frame of --size: the landmarks are not of this image size");
    }
    if (track.frames.empty()) {
      track.point_count = static_cast<int>(record.points.cols());
      if (track.point_count != 68 && track.point_count != 66)
        throw Error({sequence.path(frame), frame, "n_points"},
                    std::to_string(track.point_count) + " points; a track has 68 or 66");
    } else if (record.points.cols() != track.point_count) {
      throw Error({sequence.path(frame), frame, "n_points"}, std::to_string(record.points.cols()) +
                                                                 " points, earlier frames have " +
                                                                 std::to_string(track.point_count));
    }
    track.frames.push_back(std::move(record));
  }
  return track;
}

void write_pts_sequence(const FrameSequence& sequence, const LandmarkTrack& track) {
  const SequenceLock lock(sequence);  // one complete run wins when two write this pattern
  for (const LandmarkFrame& frame : track.frames)
    if (frame.points.cols() > 0) write_pts(sequence.path(frame.frame), frame.points);
}

}  // namespace mien
