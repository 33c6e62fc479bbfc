#include "held_out.hpp"

#include <algorithm>
#include <cmath>

#include "mien/model/ibug68.hpp"
#include "mien/model/pose.hpp"

namespace mien::test {

HeldOut held_out_mouth_error(const FaceModel& model, const LandmarkTrack& track,
                             const FitOptions& options, int k) {
  const auto held = [&](size_t index) { return index % static_cast<size_t>(k) == static_cast<size_t>(k / 2); };
  LandmarkTrack training = track;
  for (size_t i = 0; i < training.frames.size(); ++i) {
    LandmarkFrame& frame = training.frames[i];
    if (frame.points.cols() == 0 || !held(i)) continue;
    Eigen::VectorXd confidence = frame.confidence.value_or(Eigen::VectorXd::Ones(frame.points.cols()));
    for (int p = ibug68::kMouth.first; p <= ibug68::kMouth.last; ++p)
      if (const int index = ibug68::track_index(p, track.point_count); index >= 0) confidence(index) = 0;
    frame.confidence = confidence;
  }
  HeldOut out;
  out.fit = fit_shot(model, training, options);
  double squared = 0;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const LandmarkFrame& record = track.frames[i];
    if (record.points.cols() == 0 || !held(i)) continue;
    const size_t t = static_cast<size_t>(record.frame - track.frames.front().frame);
    const FitFrame& frame = out.fit.frames[t];
    for (int p = ibug68::kMouth.first; p <= ibug68::kMouth.last; ++p) {
      const int index = ibug68::track_index(p, track.point_count);
      if (index < 0 || (record.confidence && (*record.confidence)(index) <= 0)) continue;
      const int vertex = out.fit.landmark_vertices[t][static_cast<size_t>(index)];
      const Eigen::Matrix2Xd predicted =
          project(frame.pose, model.vertices(frame.beta, out.fit.gamma, std::vector<int>{vertex}));
      squared += (predicted.col(0) - record.points.col(index)).squaredNorm();
      ++out.points;
    }
  }
  out.rms_px = std::sqrt(squared / std::max(1, out.points));
  return out;
}

}  // namespace mien::test
