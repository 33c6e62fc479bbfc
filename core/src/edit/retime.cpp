#include "mien/edit/retime.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "mien/base/error.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/edit/source_path.hpp"

namespace mien {

namespace {

// DtwOptions::validate()'s ranges: a converted limit beyond them is clamped (and said).
constexpr int kMaxBand = 100000, kMaxStep = 100, kMaxHold = 100;

}  // namespace

const char* retime_method_name(RetimeMethod method) {
  return method == RetimeMethod::paper ? "paper" : "smooth";
}

RetimeMethod parse_retime_method(const std::string& name) {
  for (const RetimeMethod method : {RetimeMethod::smooth, RetimeMethod::paper})
    if (name == retime_method_name(method)) return method;
  throw Error({{}, {}, "retime"}, "unknown retime method '" + name + "' (smooth or paper)");
}

void RetimeOptions::validate() const {
  // The parts' own checks first (their messages name their fields), then the table's ranges.
  reach.validate();
  {
    // The speeds as the source path takes them; the acceleration is per second here.
    SourcePathOptions path;
    path.min_speed = speed.min_speed;
    path.max_speed = speed.max_speed;
    path.speed_cost = speed.speed_cost;
    path.bias = bias;
    path.validate();
  }
  validate_options(retime_option_table(), *this, "retime");
  if (frame_rate) require_valid_frame_rate(*frame_rate, {{}, {}, "frame_rate"});
  // The limits in frames as given, in the DTW's own ranges (its messages name the option).
  DtwOptions given;
  given.bias = bias;
  if (band_frames) given.band = *band_frames;
  if (max_step_frames) given.max_step = *max_step_frames;
  if (max_hold_frames) given.max_hold = *max_hold_frames;
  given.validate();
}

const char* frame_rate_source_name(FrameRateSource source) {
  switch (source) {
    case FrameRateSource::option:
      return "option";
    case FrameRateSource::fit:
      return "fit";
    case FrameRateSource::assumed:
      break;
  }
  return "assumed";
}

RetimeLimits retime_limits(const RetimeOptions& options,
                           const std::optional<double>& fit_frame_rate) {
  options.validate();
  RetimeLimits limits;
  if (options.frame_rate) {
    limits.frame_rate = *options.frame_rate;
    limits.frame_rate_source = FrameRateSource::option;
  } else if (fit_frame_rate) {
    limits.frame_rate = *fit_frame_rate;
    limits.frame_rate_source = FrameRateSource::fit;
  } else {
    limits.warnings.push_back("the fit states no frame rate: the retime's limits in seconds assume " +
                              format_frame_rate(kAssumedFrameRate) +
                              " fps (--fps R gives the shot's; mien seq convert and mien track "
                              "--fps carry it into the sidecars)");
  }
  const double fps = limits.frame_rate;
  // Each duration in frames, clamped to the DTW's range with a warning when it falls beyond.
  const auto convert = [&](double seconds, long frames, int low, int high, const char* name) {
    if (frames < low) frames = low;
    if (frames > high) {
      limits.warnings.push_back(std::string(name) + ": " + format_frame_rate(seconds) + " s at " +
                                format_frame_rate(fps) + " fps is " + std::to_string(frames) +
                                " frames, beyond the DTW's " + std::to_string(high) +
                                "; it runs with " + std::to_string(high));
      frames = high;
    }
    return static_cast<int>(frames);
  };
  limits.dtw.bias = options.bias;
  const RetimeLimitsInSeconds& s = options.seconds;
  // A band of some seconds is at least one frame: 0 would mean the identity map.
  limits.dtw.band = options.band_frames
                        ? *options.band_frames
                        : convert(s.band, std::lround(s.band * fps), s.band > 0 ? 1 : 0, kMaxBand,
                                  "band");
  limits.dtw.max_step = options.max_step_frames
                            ? *options.max_step_frames
                            : convert(s.max_jump, std::lround(s.max_jump * fps), 1, kMaxStep,
                                      "max_step");
  // A frame shown n times in a row is held n − 1 times.
  limits.dtw.max_hold = options.max_hold_frames
                            ? *options.max_hold_frames
                            : convert(s.max_hold, std::lround(s.max_hold * fps) - 1, 0, kMaxHold,
                                      "max_hold");
  // The acceleration per frame, no finer than the source path's grid.
  limits.max_acceleration_frames =
      std::clamp(options.speed.max_acceleration / fps, 1.0 / kSubdivisions, 100.0);
  return limits;
}

RetimeSidecar retime_shot(const FitSidecar& fit, const FaceModel& model, const EditSpec& spec,
                          const RetimeOptions& options, EditedShot* edited_out) {
  options.validate();
  // No file name here (the fit came in by value): callers that read it from a file check it
  // with the file's name first (retime_stage, mien retime).
  check_fit_matches_model(fit, model, "");
  if (fit.frames.empty()) throw Error({{}, {}, "frames"}, "the fit has no frames to retime");
  // The paper's map is pinned to the shot's ends; the smooth one has free ends.
  for (const FitFrame* end : {&fit.frames.front(), &fit.frames.back()})
    if (options.method == RetimeMethod::paper && end->pose_interpolated)
      throw Error({{}, end->frame, "pose_interpolated"},
                  "frame " + std::to_string(end->frame) +
                      " has no landmarks, and the retime map starts and ends on the shot's first "
                      "and last frames: fit a range that begins and ends on tracked frames");
  const RetimeLimits limits = retime_limits(options, fit.frame_rate);
  const EditedShot edited = apply_edits(spec, fit, model);
  if (edited_out) *edited_out = edited;
  // A lost frame's β is interpolated, not measured: never copy its face anywhere.
  DtwOptions dtw = limits.dtw;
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
  std::vector<double> positions;
  double cost = 0;
  std::vector<FrameReach> reach;
  try {
    if (options.method == RetimeMethod::paper) {
      const DtwResult warp = dynamic_time_warp(target, source, dtw);
      positions.assign(warp.map.begin(), warp.map.end());
      cost = warp.cost;
    } else {
      const FlowReachTable table(model, fit, edited, options.reach);
      for (int t = 0; t < table.frames(); ++t) reach.push_back(table.reach(t, t, 0));
      const FlowReaches reaches = [&](int t, int before, double after_weight) {
        return table.reach(t, before, after_weight).reachable;
      };
      SourcePathOptions path_options;
      path_options.band = dtw.band;
      path_options.bias = dtw.bias;
      path_options.min_speed = options.speed.min_speed;
      path_options.max_speed = options.speed.max_speed;
      path_options.max_acceleration = limits.max_acceleration_frames;
      path_options.speed_cost = options.speed.speed_cost;
      path_options.excluded = dtw.excluded;
      if (dtw.band == 0) {
        // The identity map: the expression flow alone, on every frame (lost ones too).
        for (size_t t = 0; t < source.size(); ++t) positions.push_back(static_cast<double>(t));
      } else {
        const SourcePath path = smooth_source_path(target, source, reaches, path_options);
        positions = path.position;
        cost = path.cost;
      }
    }
  } catch (const Error& error) {
    std::string lost;
    for (const FitFrame& frame : fit.frames)
      if (frame.pose_interpolated) lost += (lost.empty() ? "" : ", ") + std::to_string(frame.frame);
    if (lost.empty()) throw;
    throw Error(error.context(), error.message() + "; frames without landmarks, which the map must "
                                                   "step over: " + lost);
  }

  RetimeSidecar retime;
  retime.model = ModelReference::of(model, fit.model.name);
  retime.edit = to_json(spec);
  retime.edit["dtw"] = {{"band", dtw.band},
                        {"bias", dtw.bias},
                        {"component_weight", options.component_weight},
                        {"frame_rate", limits.frame_rate},
                        {"frame_rate_from", frame_rate_source_name(limits.frame_rate_source)}};
  if (options.method == RetimeMethod::paper) {
    retime.edit["dtw"]["max_step"] = dtw.max_step;
    retime.edit["dtw"]["max_hold"] = dtw.max_hold;
    retime.edit["retime"] = {{"method", retime_method_name(options.method)}};
  } else {
    retime.edit["retime"] = {{"method", retime_method_name(options.method)},
                             {"min_speed", options.speed.min_speed},
                             {"max_speed", options.speed.max_speed},
                             {"max_acceleration_per_frame", limits.max_acceleration_frames},
                             {"speed_cost", options.speed.speed_cost},
                             {"reach_max_residual_cm", options.reach.max_residual_cm},
                             {"reach_opening_tolerance_cm", options.reach.opening_tolerance_cm},
                             {"reach_eye_opening_tolerance_cm", options.reach.eye_opening_tolerance_cm}};
  }
  retime.source_first = fit.first_frame;
  retime.source_last = fit.last_frame;
  retime.cost = cost;
  retime.target_gamma = edited.target_gamma;
  for (size_t t = 0; t < source.size(); ++t) {
    RetimeFrame frame{fit.first_frame + static_cast<int>(t), fit.first_frame + positions[t], edited.target_beta[t],
                      {}};
    if (!reach.empty()) frame.flow_reaches = reach[t].reachable;
    retime.frames.push_back(std::move(frame));
  }
  return retime;
}

}  // namespace mien
