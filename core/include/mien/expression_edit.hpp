// The edits of §5, turned into target expressions β'_t (and identity γ') for a fitted shot:
//  - magnitude (§5.1, Eq. 25): β' = β0 + α(β − β0), β0 the neutral (a chosen frame's β or the
//    model's), α < 1 suppresses, α > 1 exaggerates; optionally only named components;
//  - replacement (§5.2): a marked range interpolated from its two boundaries, or through a
//    chosen key frame's β placed at the range's centre;
//  - identity (§5.3): γ' = γ + α(γg − γ), γg a training identity of the model or another
//    shot's fitted γ.
// A magnitude edit eases in and out over `ease_frames` at range ends inside the shot, so an
// edit never pops. Edit files: JSON schema "mien.edit", version 1 (docs/formats.md).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mien/face_model.hpp"
#include "mien/fit_sidecar.hpp"

namespace mien {

struct ExpressionEdit {
  enum class Kind { magnitude, replace, identity } kind = Kind::magnitude;
  double alpha = 1.0;
  std::optional<int> first_frame, last_frame;  // the range; absent: the whole shot (magnitude only)
  std::optional<int> neutral_frame;  // magnitude: β0 from this frame instead of the model's neutral
  std::vector<std::string> components;   // magnitude: scale only these named expressions
  std::optional<int> key_frame;          // replace: the expression to pass through
  std::optional<int> training_identity;  // identity: γg = this training identity
  std::string identity_fit;              // identity: or γg from this fit sidecar
};

struct EditSpec {
  int ease_frames = 4;
  std::vector<ExpressionEdit> edits;  // applied in order
  nlohmann::json json;                // the spec as read (kept in the retime sidecar)
};

// Throw mien::Error naming the file and the field on a wrong schema, unknown edit type,
// missing or malformed field.
EditSpec parse_edit_spec(const std::string& text, const std::string& name);
EditSpec read_edit_spec(const std::string& path);

struct EditedShot {
  std::vector<Eigen::VectorXd> target_beta;  // β'_t, one per frame of the fit
  Eigen::VectorXd target_gamma;              // γ'
};

// Applies the edits to a fit made with `model`. Throws mien::Error for frames outside the
// fit's range, unknown expression names, or an identity fit made with another model.
EditedShot apply_edits(const EditSpec& spec, const FitSidecar& fit, const FaceModel& model);

// β written as the neutral plus a mix of the model's named expressions: the weights
// (minimum-norm least squares; exact on the additive model, where the names are the modes).
Eigen::VectorXd named_expression_weights(const FaceModel& model, const Eigen::VectorXd& beta);

// How far β has gone from the neutral toward the mix of the named expressions, each at 1: the
// projection on that direction, 0 at the neutral, 1 at the mix (e.g. {"mouthSmile_L",
// "mouthSmile_R"}: the smile strength). Throws mien::Error on an unknown name.
double expression_strength(const FaceModel& model, const Eigen::VectorXd& beta,
                           const std::vector<std::string>& names);

// Where a per-frame strength peaks: the median over the shot, the index of the largest value
// and the section around it that stays above half-way from the median to the peak (the
// median, not zero: a fit's β also carries the person's resting face). Indices into
// `values`; throws mien::Error when it is empty.
struct StrengthPeak {
  double median = 0, peak = 0;
  size_t peak_index = 0, first = 0, last = 0;
};
StrengthPeak find_strength_peak(const std::vector<double>& values);

// Weight of an eased edit at `frame` over [first, last]: 0 outside, rising smoothly to 1
// over `ease` frames at each end that lies inside [shot_first, shot_last].
double ease_weight(int frame, int first, int last, int ease, int shot_first, int shot_last);

}  // namespace mien
