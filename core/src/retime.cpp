#include "mien/retime.hpp"

#include <cmath>

namespace mien {

RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const DtwOptions& dtw) {
  check_fit_matches_model(fit, model, fit.landmarks_file);
  const EditedShot edited = apply_edits(spec, fit, model);
  // Distances in units of one whole named expression (as the fit's λ's), so that the bias
  // and the reported cost mean the same on every model: 1 in the additive layout, ≈ 7.4 β
  // units in the default bilinear one.
  const double unit = std::sqrt(model.mean_squared_expression_delta());
  std::vector<Eigen::VectorXd> source, target;
  for (const FitFrame& frame : fit.frames) source.push_back(frame.beta / unit);
  for (const Eigen::VectorXd& beta : edited.target_beta) target.push_back(beta / unit);
  const DtwResult warp = dynamic_time_warp(target, source, dtw);

  RetimeSidecar retime;
  retime.model_name = fit.model_name;
  retime.model_checksum = model.checksum();
  retime.expression_modes = model.expression_modes();
  retime.identity_modes = model.identity_modes();
  retime.edit = spec.json;
  retime.edit["dtw"] = {{"band", dtw.band},
                        {"max_step", dtw.max_step},
                        {"max_hold", dtw.max_hold},
                        {"bias", dtw.bias}};
  retime.source_first = fit.first_frame;
  retime.source_last = fit.last_frame;
  retime.cost = warp.cost;
  retime.target_gamma = edited.target_gamma;
  for (size_t t = 0; t < source.size(); ++t)
    retime.frames.push_back({fit.first_frame + static_cast<int>(t), fit.first_frame + warp.map[t],
                             edited.target_beta[t]});
  return retime;
}

}  // namespace mien
