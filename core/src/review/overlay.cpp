#include "mien/review/overlay.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/image/srgb.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/pose.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace mien {
namespace {

// Composites `colour` at coverage k over pixel p.
void blend(float* p, int channels, const OverlayColour& colour, double k) {
  const float w = static_cast<float>(std::clamp(k, 0.0, 1.0));
  if (w <= 0) return;
  const float keep = 1 - colour.a * w;
  const float c[3] = {colour.r, colour.g, colour.b};
  for (int i = 0; i < std::min(channels, 3); ++i) p[i] = c[i] * w + p[i] * keep;
  if (channels >= 4) p[3] = colour.a * w + p[3] * keep;
}

// Coverage of a pixel whose centre is `distance` from a stroke edge at `half_width`: a
// one-pixel linear ramp, which anti-aliases edges at any size.
double coverage(double distance, double half_width) {
  return std::clamp(half_width + 0.5 - distance, 0.0, 1.0);
}

Rect clip_box(const Rect& roi, double x0, double y0, double x1, double y1) {
  const int left = static_cast<int>(std::floor(x0)), top = static_cast<int>(std::floor(y0));
  const int right = static_cast<int>(std::ceil(x1)), bottom = static_cast<int>(std::ceil(y1));
  return intersect(roi, Rect{left, top, std::max(0, right - left), std::max(0, bottom - top)});
}

OverlayColour linear_colour(float r, float g, float b, float a) { return {r * a, g * a, b * a, a}; }

}  // namespace

void draw_segment(const ImageView& view, const Rect& roi, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b, double width, const OverlayColour& colour) {
  if (!a.allFinite() || !b.allFinite()) return;
  const double h = width / 2, pad = h + 1;
  const Rect box = clip_box(intersect(roi, view.bounds), std::min(a.x(), b.x()) - pad,
                            std::min(a.y(), b.y()) - pad, std::max(a.x(), b.x()) + pad,
                            std::max(a.y(), b.y()) + pad);
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const double u = length2 > 0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
      blend(view.pixel(x, y), view.channels, colour, coverage((a + u * d - p).norm(), h));
    }
}

void draw_dot(const ImageView& view, const Rect& roi, const Eigen::Vector2d& centre, double radius,
              const OverlayColour& colour) {
  if (!centre.allFinite()) return;
  const double pad = radius + 1;
  const Rect box = clip_box(intersect(roi, view.bounds), centre.x() - pad, centre.y() - pad,
                            centre.x() + pad, centre.y() + pad);
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const double distance = (Eigen::Vector2d(x + 0.5, y + 0.5) - centre).norm();
      blend(view.pixel(x, y), view.channels, colour, coverage(distance, radius));
    }
}

double marker_radius(const Eigen::Matrix2Xd& points) {
  if (points.cols() == 0 || !points.allFinite()) return 1;
  const double width = points.row(0).maxCoeff() - points.row(0).minCoeff();
  return std::max(1.0, 0.012 * width);
}

void draw_landmark_overlay(const ImageView& view, const Rect& roi, const LandmarkFrame& landmarks,
                           int point_count, const OverlayTransform& transform) {
  if (landmarks.points.cols() == 0) {  // lost: a red border, 1 % of the frame's shorter side
    const OverlayColour red = linear_colour(1, 0, 0, 1);
    const Rect& b = view.bounds;
    const int t = std::max(2, std::min(b.width, b.height) / 100);
    for (const Rect& edge : {Rect{b.x, b.y, b.width, t}, Rect{b.x, b.y + b.height - t, b.width, t},
                             Rect{b.x, b.y, t, b.height}, Rect{b.x + b.width - t, b.y, t, b.height}}) {
      const Rect r = intersect(edge, roi);
      for (int y = r.y; y < r.y + r.height; ++y)
        for (int x = r.x; x < r.x + r.width; ++x) blend(view.pixel(x, y), view.channels, red, 1);
    }
    return;
  }
  Eigen::Matrix2Xd points(2, landmarks.points.cols());
  for (Eigen::Index k = 0; k < points.cols(); ++k) points.col(k) = transform.apply(landmarks.points.col(k));
  const double radius = marker_radius(points);
  const bool detected = landmarks.state == TrackState::detected;
  const auto colour = [&](Eigen::Index k) {
    const float a = landmarks.confidence ? static_cast<float>(0.3 + 0.7 * (*landmarks.confidence)(k)) : 1.0f;
    return detected ? linear_colour(0.01f, 1.0f, 0.03f, a) : linear_colour(1.0f, 0.8f, 0.01f, a);
  };
  // The outline first, thin, so that the dots sit on top of it.
  for (const ibug68::Polyline& line : ibug68::kOutlines) {
    const int n = line.range.size();
    for (int i = 0; i < (line.closed ? n : n - 1); ++i) {
      const int from = ibug68::track_index(line.range.first + i, point_count),
                to = ibug68::track_index(line.range.first + (i + 1) % n, point_count);
      if (from < 0 || to < 0 || from >= points.cols() || to >= points.cols()) continue;
      OverlayColour c = colour(from);
      for (float* v : {&c.r, &c.g, &c.b, &c.a}) *v *= 0.6f;
      draw_segment(view, roi, points.col(from), points.col(to), radius * 0.4, c);
    }
  }
  for (Eigen::Index k = 0; k < points.cols(); ++k) draw_dot(view, roi, points.col(k), radius, colour(k));
}

void draw_fit_overlay(const ImageView& view, const Rect& roi, const FaceModel& model,
                      const FitSidecar& fit, const FitFrame& frame, const LandmarkFrame* tracked,
                      int point_count, const OverlayTransform& transform) {
  if (frame.beta.size() != model.expression_modes() || fit.gamma.size() != model.identity_modes())
    throw Error({{}, frame.frame, "beta"}, "the fit was not made with this model");
  const Eigen::Matrix3Xd shape = model.shape(frame.beta, fit.gamma);
  const Eigen::Matrix2Xd image = project(frame.pose, shape);
  Eigen::Matrix2Xd at(2, image.cols());
  for (Eigen::Index v = 0; v < image.cols(); ++v) at.col(v) = transform.apply(image.col(v));
  const Eigen::Matrix3d rotation = rotation_matrix(frame.pose);

  // The landmarks' fitted vertices, for the marker size and the correspondences.
  std::vector<int> vertices = frame.landmark_vertices;
  if (vertices.empty())  // an older sidecar: the model's fixed landmark vertices
    for (int i = 0; i < point_count; ++i)
      vertices.push_back(model.landmarks_ibug68()[static_cast<size_t>(ibug68::point_of(i, point_count))]);
  Eigen::Matrix2Xd fitted(2, static_cast<Eigen::Index>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (vertices[i] < 0 || vertices[i] >= at.cols())
      throw Error({{}, frame.frame, "landmark_vertices"},
                  "vertex " + std::to_string(vertices[i]) + " is not a vertex of the model");
    fitted.col(static_cast<Eigen::Index>(i)) = at.col(vertices[i]);
  }
  const double radius = marker_radius(fitted);

  // Mesh edges of the triangles facing the camera (z toward the camera after rotation), each
  // drawn from its triangle so shared edges darken slightly: readable as a surface.
  const Eigen::Matrix3Xi& triangles = model.triangles();
  const OverlayColour grey = linear_colour(0.6f, 0.6f, 0.6f, 0.18f);
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    const Eigen::Vector3d a = shape.col(triangles(0, f)), b = shape.col(triangles(1, f)),
                          c = shape.col(triangles(2, f));
    if ((rotation * (b - a).cross(c - a)).z() <= 0) continue;
    for (int e = 0; e < 3; ++e)
      draw_segment(view, roi, at.col(triangles(e, f)), at.col(triangles((e + 1) % 3, f)), 0.5, grey);
  }
  // Fitted vertices, then on top the residuals: a red line from each to its tracked point,
  // which ends in a small red dot (so a large residual shows as a red tail off the marker).
  const OverlayColour red = linear_colour(1.0f, 0.05f, 0.02f, 0.9f);
  const OverlayColour blue = linear_colour(0.05f, 0.25f, 1.0f, 1.0f);
  const OverlayColour orange = linear_colour(1.0f, 0.35f, 0.0f, 1.0f);
  const bool has_points = tracked && tracked->points.cols() == fitted.cols();
  for (Eigen::Index i = 0; i < fitted.cols(); ++i) {
    const bool contour = ibug68::kJaw.contains(ibug68::point_of(static_cast<int>(i), point_count));
    draw_dot(view, roi, fitted.col(i), contour ? radius * 1.2 : radius, contour ? orange : blue);
  }
  if (!has_points) return;
  for (Eigen::Index i = 0; i < fitted.cols(); ++i) {
    const Eigen::Vector2d point = transform.apply(tracked->points.col(i));
    draw_segment(view, roi, point, fitted.col(i), radius * 0.35, red);
    draw_dot(view, roi, point, radius * 0.45, red);
  }
}

Image draw_landmarks(const Image& frame, const LandmarkFrame& landmarks) {
  Image out;
  out.display_window = out.data_window = frame.display_window;
  out.channels = {"R", "G", "B"};
  out.file_pixel_type = PixelType::uint8;
  out.pixels.assign(out.value_count(), 0.0f);
  // Display-encoded like the PNG it becomes: linear (float) frames through the sRGB curve.
  const bool linear = encoding_of(frame) == PixelEncoding::linear;
  const int channels = frame.channel_count();
  for (int y = 0; y < frame.data_window.height; ++y)
    for (int x = 0; x < frame.data_window.width; ++x) {
      const int ox = x + frame.data_window.x - out.display_window.x,
                oy = y + frame.data_window.y - out.display_window.y;
      if (ox < 0 || oy < 0 || ox >= out.data_window.width || oy >= out.data_window.height) continue;
      for (int c = 0; c < 3; ++c) {
        const double v = frame.at(x, y, std::min(c, channels - 1));
        out.at(ox, oy, c) = static_cast<float>(linear ? srgb_encode(v) : std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0);
      }
    }
  const ImageView view = view_of(out);
  draw_landmark_overlay(view, view.bounds, landmarks, static_cast<int>(landmarks.points.cols() == 66 ? 66 : 68));
  return out;
}

}  // namespace mien
