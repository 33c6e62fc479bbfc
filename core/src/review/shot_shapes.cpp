#include "mien/review/shot_shapes.hpp"

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/pixels/edit_frames.hpp"

namespace mien {

Eigen::Matrix3Xd fitted_face(const FaceModel& model, const FitSidecar& fit, int frame,
                             const std::string& fit_path) {
  check_fit_matches_model(fit, model, fit_path);
  if (frame < fit.first_frame || frame > fit.last_frame)
    throw Error({fit_path, frame, {}}, "no such frame in the fit (frames " +
                                           std::to_string(fit.first_frame) + "-" +
                                           std::to_string(fit.last_frame) + ")");
  return model.shape(fit.frames[static_cast<size_t>(frame - fit.first_frame)].beta, fit.gamma);
}

void check_retime_matches_model(const RetimeSidecar& retime, const FaceModel& model,
                                const std::string& retime_path) {
  // The sidecar reader checks β' against the declared modes; those and the checksum must be
  // this model's, or the coefficients mean nothing here.
  if (!retime.model.is(model) || retime.target_gamma.size() != model.identity_modes())
    throw Error({retime_path, {}, "model.checksum"},
                "the retime was made with model " + retime.model.describe() +
                    ", not with the model given " + ModelReference::of(model, "").describe());
}

Eigen::Matrix3Xd edited_face(const FaceModel& model, const RetimeSidecar& retime, int frame,
                             const std::string& retime_path) {
  check_retime_matches_model(retime, model, retime_path);
  const RetimeFrame* found = find_retime_frame(retime, frame);
  if (!found) throw Error({retime_path, frame, {}}, "the retime sidecar has no such output frame");
  return model.shape(found->target_beta, retime.target_gamma);
}

}  // namespace mien
