// Overlays for review: what the tracker found and what the fit made of it, drawn over a
// frame. The same drawing serves the nodes (over the host's linear, premultiplied RGBA
// image, in place) and the command line's review PNGs (over a display-encoded copy).
//
// Strokes are anti-aliased by coverage (the distance of the pixel centre to the stroke) and
// composited "over": v = c·k + v·(1 − a·k) for premultiplied colour c, alpha a, coverage k;
// a fourth channel is alpha and becomes a·k + v·(1 − a·k). Sizes follow the face, not the
// frame: a marker is a fixed fraction of the face's width, so a small face in a big frame
// still shows its points apart.
#pragma once

#include <Eigen/Core>

#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien {

// Premultiplied colour: r, g, b already multiplied by a.
struct OverlayColour {
  float r = 0, g = 0, b = 0, a = 1;
};

// Where image coordinates land in the view: p' = scale · p (render scale of a host, 1 for
// a full-size frame). Bounds of the view are in the scaled coordinates.
struct OverlayTransform {
  double scale_x = 1, scale_y = 1;
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return {p.x() * scale_x, p.y() * scale_y}; }
};

// Strokes into `view` within `roi` (the view's pixels, image coordinates of the view).
void draw_segment(const ImageView& view, const Rect& roi, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b, double width, const OverlayColour& colour);
void draw_dot(const ImageView& view, const Rect& roi, const Eigen::Vector2d& centre, double radius,
              const OverlayColour& colour);

// The marker radius for a face whose points are `points` (image coordinates): 1.2 % of the
// width of their box, at least 1 px.
double marker_radius(const Eigen::Matrix2Xd& points);

// The tracked landmarks of a frame: the face's outline (mien/model/ibug68.hpp) and a dot per point,
// green where detected, yellow where tracked (colours given linear); a lost frame gets a red
// border. Points fade with their confidence.
void draw_landmark_overlay(const ImageView& view, const Rect& roi, const LandmarkFrame& landmarks,
                           int point_count, const OverlayTransform& transform = {});

// The fit of one frame (§3, Fig. 2): the fitted mesh's edges facing the camera (thin, grey),
// each landmark's fitted vertex projected (blue) joined to its tracked point (red line:
// the residual), and the contour landmarks' matched vertices (orange, the silhouette
// correspondence of §3.1.2). `tracked` may be null (no landmarks: the mesh and projections
// only). `contour_vertices` are the frame's matched jaw vertices (FitFrame).
void draw_fit_overlay(const ImageView& view, const Rect& roi, const FaceModel& model,
                      const FitSidecar& fit, const FitFrame& frame, const LandmarkFrame* tracked,
                      int point_count, const OverlayTransform& transform = {});

// A display-encoded (sRGB, 8-bit when written) RGB copy of `frame` with its landmarks drawn:
// the review frames of `mien track --overlay`.
Image draw_landmarks(const Image& frame, const LandmarkFrame& landmarks);

}  // namespace mien
