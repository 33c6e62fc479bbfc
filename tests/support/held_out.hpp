// Held-out landmark error of a fit, measured to convergence: the yardstick the tests and
// bench/fit_smoothing use to judge `--smoothing auto` independently of the search's own
// short fits (core/src/fit/smoothing.cpp). The mouth points (iBUG 48-67) of every k-th frame
// (counted from the track's first record, half a period in, as bench/fit_crossval) are held
// out, the track is fitted, and those points are predicted from the frame's fitted pose,
// identity and expression.
#pragma once

#include "mien/fit/fit.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien::test {

struct HeldOut {
  double rms_px = 0;  // over the held-out points, in the frame's pixels
  int points = 0;
  FitResult fit;  // the fit without them
};

HeldOut held_out_mouth_error(const FaceModel& model, const LandmarkTrack& track,
                             const FitOptions& options, int k = 5);

}  // namespace mien::test
