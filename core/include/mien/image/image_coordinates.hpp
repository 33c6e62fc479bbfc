// Mien's one convention for 2D points (landmarks, projections, flow): "image coordinates",
// in pixels of the full-resolution frame, origin at the top-left corner of the display
// window, x right, y down. Pixel (i, j) covers [i, i+1) × [j, j+1); its centre is
// (i + 0.5, j + 0.5). Every other convention is converted here, and only here.
#pragma once

#include <Eigen/Core>

namespace mien {

// iBUG / 300-W .pts files are 1-based: (1, 1) is the centre of the top-left pixel (the
// convention menpo documents and undoes by subtracting 1).
inline Eigen::Vector2d from_pts_coordinates(const Eigen::Vector2d& p) { return p.array() - 0.5; }
inline Eigen::Vector2d to_pts_coordinates(const Eigen::Vector2d& p) { return p.array() + 0.5; }

// dlib and OpenCV address pixels by integer index: (0, 0) is the centre of the top-left pixel.
inline Eigen::Vector2d from_pixel_index(const Eigen::Vector2d& p) { return p.array() + 0.5; }
inline Eigen::Vector2d to_pixel_index(const Eigen::Vector2d& p) { return p.array() - 0.5; }

// OFX canonical coordinates: origin at the bottom-left, y up, x in square (canonical)
// units, so x is scaled by the pixel aspect ratio. `display_height` in pixels.
inline Eigen::Vector2d to_ofx_canonical(const Eigen::Vector2d& p, double display_height,
                                        double pixel_aspect) {
  return {p.x() * pixel_aspect, display_height - p.y()};
}
inline Eigen::Vector2d from_ofx_canonical(const Eigen::Vector2d& p, double display_height,
                                          double pixel_aspect) {
  return {p.x() / pixel_aspect, display_height - p.y()};
}

}  // namespace mien
