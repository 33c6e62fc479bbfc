// What each output frame of an edit is made of, from the fit and retime sidecars: the
// source position s(t) (a frame, or a point between two), and the two faces the expression flow moves between — frame j's
// face as fitted (β_j, γ, R_j) and the face frame t should show (β'_t, γ', R_t).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/model/face_model.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien {

// Where frame t's flow starts. A retimed edit moves the face of the image at s(t); in a host
// that gives a node no other frame than t (OpenFX's filter context: melt and the editors built
// on it) the flow starts from frame t itself and alone moves its face to the target, which is
// the retimed edit exactly wherever s(t) = t (every frame of an identity retime, band 0).
enum class FlowStart { retimed_source, frame_itself };

// The retime record of output frame t, or nullptr when the sidecar has none.
const RetimeFrame* find_retime_frame(const RetimeSidecar& retime, int t);

// The face at source position s(t), as the fit gives it: the frame's β and pose, or between two
// frames theirs interpolated linearly (as the interpolated image is). The fit must hold both.
struct SourceFace {
  Eigen::VectorXd beta;
  Pose pose;
};
SourceFace source_face(const FitSidecar& fit, const RetimeFrame& frame);

// True when the edit leaves frame t alone: the flow starts from frame t (s(t) = t, or
// `start` is frame_itself), β'_t = β_t and γ' = γ exactly (false for a frame the sidecars do
// not both hold). Needs no model: a Boundary Blend node answers its host's identity question
// with it.
bool edit_leaves_frame_alone(const FitSidecar& fit, const RetimeSidecar& retime, int t,
                             FlowStart start = FlowStart::retimed_source);

class EditFrames {
 public:
  // Checks that the two sidecars belong together (same model, every retimed frame and its
  // source frame inside the fit) and that both match `model`; throws mien::Error naming
  // `retime_path` and the frame otherwise. Keeps references: the arguments must outlive it.
  EditFrames(const FaceModel& model, const FitSidecar& fit, const RetimeSidecar& retime,
             const std::string& retime_path);

  // The output frames, ascending.
  const std::vector<int>& frames() const { return frames_; }
  bool has_frame(int t) const;
  double source_position(int t) const;  // s(t)
  // True when the edit leaves frame t alone: s(t) = t, β'_t = β_t and γ' = γ exactly. Such a
  // frame's output is I_t itself, without any flow being computed.
  bool leaves_alone(int t) const;
  // The two faces of frame t (3 × N shapes, cm). The source face is s(t)'s (between two
  // source frames their β and pose interpolated linearly), or frame t's own for frame_itself.
  FlowFaces faces(int t, FlowStart start = FlowStart::retimed_source) const;

 private:
  const RetimeFrame& retime_frame(int t) const;
  const FitFrame& fit_frame(int frame) const;

  const FitSidecar& fit_;
  const RetimeSidecar& retime_;
  std::string retime_path_;
  std::vector<int> frames_;
  // V ×γ γ and V ×γ γ' over every vertex (3N × E): a shape is then one product with β.
  Eigen::MatrixXd source_basis_, target_basis_;
  Eigen::VectorXd mean_;
  bool identity_changed_ = false;
};

}  // namespace mien
