#include "mien/pixels/edit_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

Eigen::Matrix3Xd as_shape(const Eigen::VectorXd& rows) {
  return Eigen::Map<const Eigen::Matrix3Xd>(rows.data(), 3, rows.size() / 3);
}

}  // namespace

const RetimeFrame* find_retime_frame(const RetimeSidecar& retime, int t) {
  const auto found = std::lower_bound(retime.frames.begin(), retime.frames.end(), t,
                                      [](const RetimeFrame& frame, int value) { return frame.frame < value; });
  return found != retime.frames.end() && found->frame == t ? &*found : nullptr;
}

SourceFace source_face(const FitSidecar& fit, const RetimeFrame& frame) {
  const FitFrame& before = fit.frames[static_cast<size_t>(frame.source_before() - fit.first_frame)];
  const double after_weight = frame.source_fraction();
  if (after_weight == 0) return {before.beta, before.pose};
  // Between two source frames the face is theirs interpolated (mien/pixels/frame_interpolation.hpp): its
  // expression and pose likewise, so that the flow starts from the face the image shows.
  const FitFrame& after = fit.frames[static_cast<size_t>(frame.source_before() + 1 - fit.first_frame)];
  return {(1 - after_weight) * before.beta + after_weight * after.beta,
          interpolate_pose(before.pose, after.pose, after_weight)};
}

bool edit_leaves_frame_alone(const FitSidecar& fit, const RetimeSidecar& retime, int t,
                             FlowStart start) {
  const RetimeFrame* frame = find_retime_frame(retime, t);
  const FitFrame* fitted = fit.find(t);
  if (!frame || !fitted) return false;
  if (start == FlowStart::retimed_source && frame->source_position != t) return false;
  return retime.target_gamma == fit.gamma && frame->target_beta == fitted->beta;
}

EditFrames::EditFrames(const FaceModel& model, const FitSidecar& fit, const RetimeSidecar& retime,
                       const std::string& retime_path)
    : fit_(fit), retime_(retime), retime_path_(retime_path) {
  // The fit came in by value: callers that read it from a file check it with that file's
  // name first (require_usable_retime).
  check_fit_matches_model(fit, model, "");
  if (!retime.model.same_as(fit.model))
    throw Error({retime_path, {}, "model"}, "made with another model than the fit (" +
                                                retime.model.describe() + " vs " +
                                                fit.model.describe() + ")");
  for (const RetimeFrame& frame : retime.frames) {
    // A position between two source frames needs both.
    for (const int needed : {frame.frame, frame.source_before(),
                             static_cast<int>(std::ceil(frame.source_position))})
      if (needed < fit.first_frame || needed > fit.last_frame)
        throw Error({retime_path, frame.frame, "frames"},
                    "frame " + std::to_string(needed) + " lies outside the fit's frames " +
                        std::to_string(fit.first_frame) + "-" + std::to_string(fit.last_frame));
    frames_.push_back(frame.frame);
  }
  if (retime.target_gamma.size() != fit.gamma.size())
    throw Error({retime_path, {}, "target_gamma"}, "has the wrong length for the fit");
  identity_changed_ = retime.target_gamma != fit.gamma;

  std::vector<int> all(static_cast<size_t>(model.vertex_count()));
  std::iota(all.begin(), all.end(), 0);
  mean_ = model.mean_rows(all);
  source_basis_ = model.expression_basis(fit.gamma, all);
  target_basis_ = identity_changed_ ? model.expression_basis(retime.target_gamma, all) : source_basis_;
}

bool EditFrames::has_frame(int t) const { return find_retime_frame(retime_, t) != nullptr; }

const RetimeFrame& EditFrames::retime_frame(int t) const {
  const RetimeFrame* frame = find_retime_frame(retime_, t);
  if (!frame) throw Error({retime_path_, t, {}}, "the retime sidecar has no such output frame");
  return *frame;
}

const FitFrame& EditFrames::fit_frame(int frame) const {
  return fit_.frames[static_cast<size_t>(frame - fit_.first_frame)];
}

double EditFrames::source_position(int t) const { return retime_frame(t).source_position; }

bool EditFrames::leaves_alone(int t) const {
  retime_frame(t);  // refuses a frame the sidecar does not hold
  return edit_leaves_frame_alone(fit_, retime_, t);
}

FlowFaces EditFrames::faces(int t, FlowStart start) const {
  const RetimeFrame& frame = retime_frame(t);
  const SourceFace source = start == FlowStart::frame_itself
                                ? SourceFace{fit_frame(t).beta, fit_frame(t).pose}
                                : source_face(fit_, frame);
  FlowFaces faces;
  faces.source_shape = as_shape(mean_ + source_basis_ * source.beta);
  faces.source_pose = source.pose;
  faces.target_shape = as_shape(mean_ + target_basis_ * frame.target_beta);
  faces.target_pose = fit_frame(t).pose;
  return faces;
}

}  // namespace mien
