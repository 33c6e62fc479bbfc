#include "mien/retime.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "mien/error.hpp"

namespace mien {

void RetimeOptions::validate() const {
  if (!std::isfinite(component_weight) || component_weight < 0 || component_weight > 1e6)
    throw Error({{}, {}, "component_weight"}, "must be from 0 to 1e6");
  dtw.validate();
}

RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const RetimeOptions& options, EditedShot* edited_out) {
  options.validate();
  // No file name here (the fit came in by value): callers that read it from a file check it
  // with the file's name first (retime_stage, mien retime).
  check_fit_matches_model(fit, model, "");
  if (fit.frames.empty()) throw Error({{}, {}, "frames"}, "the fit has no frames to retime");
  for (const FitFrame* end : {&fit.frames.front(), &fit.frames.back()})
    if (end->pose_interpolated)
      throw Error({{}, end->frame, "pose_interpolated"},
                  "frame " + std::to_string(end->frame) +
                      " has no landmarks, and the retime map starts and ends on the shot's first "
                      "and last frames: fit a range that begins and ends on tracked frames");
  const EditedShot edited = apply_edits(spec, fit, model);
  if (edited_out) *edited_out = edited;
  // A lost frame's β is interpolated, not measured: never copy its face anywhere.
  DtwOptions dtw = options.dtw;
  dtw.excluded.assign(fit.frames.size(), false);
  for (size_t j = 0; j < fit.frames.size(); ++j) dtw.excluded[j] = fit.frames[j].pose_interpolated;
  // Distances in units of one whole named expression (as the fit's λ's), so that the bias
  // and the reported cost mean the same on every model: 1 in the additive layout, ≈ 7.4 β
  // units in the default bilinear one.
  const double unit = std::sqrt(model.mean_squared_expression_delta());
  std::vector<Eigen::VectorXd> source, target;
  for (const FitFrame& frame : fit.frames) source.push_back(frame.beta / unit);
  for (const Eigen::VectorXd& beta : edited.target_beta) target.push_back(beta / unit);
  // Weighting toward the edited components: x + (w − 1) Q Qᵀ x, Q an orthonormal basis of
  // the named expressions' deltas, so ‖·‖ counts their span w times.
  std::vector<std::string> names;
  for (const ExpressionEdit& edit : spec.edits)
    if (edit.kind == ExpressionEdit::Kind::magnitude)
      for (const std::string& name : edit.components)
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  if (!names.empty() && options.component_weight != 1) {
    Eigen::MatrixXd deltas(model.expression_modes(), static_cast<Eigen::Index>(names.size()));
    for (size_t k = 0; k < names.size(); ++k)
      deltas.col(static_cast<Eigen::Index>(k)) =
          model.named_expression(names[k]) - model.neutral_expression();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(deltas);
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(deltas.rows(),
                                                                             deltas.cols());
    for (auto* sequence : {&source, &target})
      for (Eigen::VectorXd& x : *sequence)
        x += (options.component_weight - 1) * (q * (q.transpose() * x));
  }
  DtwResult warp;
  try {
    warp = dynamic_time_warp(target, source, dtw);
  } catch (const Error& error) {
    std::string lost;
    for (const FitFrame& frame : fit.frames)
      if (frame.pose_interpolated) lost += (lost.empty() ? "" : ", ") + std::to_string(frame.frame);
    if (lost.empty()) throw;
    throw Error(error.context(), error.message() + "; frames without landmarks, which the map must "
                                                   "step over: " + lost);
  }

  RetimeSidecar retime;
  retime.model_name = fit.model_name;
  retime.model_checksum = model.checksum();
  retime.expression_modes = model.expression_modes();
  retime.identity_modes = model.identity_modes();
  retime.edit = to_json(spec);
  retime.edit["dtw"] = {{"band", dtw.band},
                        {"max_step", dtw.max_step},
                        {"max_hold", dtw.max_hold},
                        {"bias", dtw.bias},
                        {"component_weight", options.component_weight}};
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
