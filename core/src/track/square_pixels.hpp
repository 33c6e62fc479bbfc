// Frames with non-square pixels (anamorphic, DV, phone footage) resampled to square ones for
// the tracker: dlib's detector and 68-point predictor were trained on square-pixel faces, and
// a face squeezed to 0.75 of its width is not one they know. Private to the tracker
// (core/src/track/landmark_tracker.cpp).
//
// Coordinates are continuous (mien/image/image_coordinates.hpp) in both images: a point at x in the
// frame lies at x · x_scale in the square image, y unchanged.
#pragma once

#include "track/rotated_view.hpp"

namespace mien {

// The image `pixel_aspect` (a pixel's width / height) wide pixels describe, resampled
// horizontally to round(width · pixel_aspect) square columns. Returns the x scale that
// width change makes (new width / old width: pixel_aspect up to the rounding); 1, with the
// image untouched, when the pixels are square already.
double resample_to_square_pixels(GrayImage& gray, double pixel_aspect);

}  // namespace mien
