// The edits of §5, turned into target expressions β'_t (and identity γ') for a fitted shot:
//  - magnitude (§5.1, Eq. 25): β' = β0 + α(β − β0), β0 the neutral (by default a frame of the
//    shot, see shot_neutral_frame; or a chosen frame's β, or the model's), α < 1 suppresses,
//    α > 1 exaggerates; optionally only named components;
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

#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"

namespace mien {

struct ExpressionEdit {
  enum class Kind { magnitude, replace, identity } kind = Kind::magnitude;
  double alpha = 1.0;
  std::optional<int> first_frame, last_frame;  // the range; absent: the whole shot (magnitude only)
  std::optional<int> neutral_frame;            // magnitude: β0 from this frame
  bool model_neutral = false;            // magnitude: β0 the model's neutral ("neutral": "model");
                                         // neither: the shot's neutral frame (shot_neutral_frame)
  std::vector<std::string> components;   // magnitude: scale only these named expressions
  std::optional<int> key_frame;          // replace: the expression to pass through
  std::optional<int> training_identity;  // identity: γg = this training identity
  std::string identity_fit;              // identity: or γg from this fit sidecar,
  Eigen::VectorXd identity_fit_gamma;    // whose γ load_identity_fits reads (empty until then)
};

struct EditSpec {
  int ease_frames = 4;
  std::vector<ExpressionEdit> edits;  // applied in order
};

// The edit file's JSON ("mien.edit", version 1) for `spec`: what parse_edit_spec reads back
// into the same spec. The retime sidecar records it, so a CLI, a node or a script that builds
// an EditSpec in code never writes the format by hand (and unknown fields a user's file
// carried are not copied along).
nlohmann::json to_json(const EditSpec& spec);

// Throw mien::Error naming the file and the field on a wrong schema, unknown edit type,
// missing or malformed field.
EditSpec parse_edit_spec(const std::string& text, const std::string& name);
EditSpec read_edit_spec(const std::string& path);

struct EditedShot {
  std::vector<Eigen::VectorXd> target_beta;  // β'_t, one per frame of the fit
  Eigen::VectorXd target_gamma;              // γ'
  // Per edit, the frame whose β was the magnitude edit's neutral (absent: the model's neutral,
  // or not a magnitude edit), so that a caller can say which frame the shot's rule chose.
  std::vector<std::optional<int>> neutral_frames;
};

// The neutral a magnitude edit scales about unless told otherwise, among the frames with
// landmarks: with `components`, the frame at the kNeutralPercentile of their strength
// (expression_strength of their mix), where they are weakest apart from the few lowest
// frames, which on real fits are often glitches (cap12: the lowest smile is −0.96, the 10th
// percentile −0.60, the median −0.52); without, the frame whose β is nearest the model's
// neutral (Euclidean in β). The model's neutral itself is the average person's rest, not this
// person's: scaling toward it can move a face away from its own rest (raise a smile while
// suppressing one). Ties go to the earliest frame. Throws mien::Error when no frame has
// landmarks.
constexpr double kNeutralPercentile = 0.1;
int shot_neutral_frame(const FitSidecar& fit, const FaceModel& model,
                       const std::vector<std::string>& components = {});

// Applies the edits to a fit made with `model`. Throws mien::Error for frames outside the
// fit's range, a neutral or key frame whose landmarks were lost (pose interpolated: its β is a
// guess), unknown expression names, or an identity edit whose fit load_identity_fits has not
// read (it checks that fit's model).
EditedShot apply_edits(const EditSpec& spec, const FitSidecar& fit, const FaceModel& model);

// Reads the fit sidecar of every identity edit that names one (`identity_fit`), checks it was
// made with `model`, and keeps its γ in the edit (`identity_fit_gamma`): the file I/O that
// apply_edits, which is only the mathematics, does not do. retime_fit_file calls it; code that
// builds a spec with an identity fit and calls retime_shot itself calls it first (apply_edits
// refuses an identity fit not loaded). Errors name the fit file.
void load_identity_fits(EditSpec& spec, const FaceModel& model);

// β written as the neutral plus a mix of the model's named expressions: the weights
// (minimum-norm least squares; exact on the additive model, where the names are the modes).
Eigen::VectorXd named_expression_weights(const FaceModel& model, const Eigen::VectorXd& beta);

// How far β has gone from the neutral toward the mix of the named expressions, each at 1: the
// projection on that direction, 0 at the neutral, 1 at the mix (e.g. {"mouthSmile_L",
// "mouthSmile_R"}: the smile strength). Throws mien::Error on an unknown name.
double expression_strength(const FaceModel& model, const Eigen::VectorXd& beta,
                           const std::vector<std::string>& names);

// Expression names as the CLI takes them (`--components`, `--strength`): "a+b", one set of
// names (a sum, or the components of one edit). "a,b" means the same (the form `--components`
// used first). Throws mien::Error naming `option` on an empty name ("a++b", "a+").
std::vector<std::string> parse_expression_names(const std::string& list, const std::string& option);

// Where a per-frame strength peaks: the median over the shot, the index of the largest value
// and the section around it that stays above half-way from the median to the peak (the
// median, not zero: a fit's β also carries the person's resting face). Indices into
// `values`; throws mien::Error when it is empty.
//
// The peak is *clear* when it rises at least kClearPeakRise above the median: a tenth of the
// named expressions at full strength (the strength's unit). Below that the expression does
// not meaningfully occur in the shot — the largest value is noise on the resting face — and
// `mien expressions` says so instead of offering a section. The sign is no guide: franck's
// fitted smile is negative in every frame of 2376-2535 (median −0.58) yet rises 0.24 at his
// smile (his resting face projects negatively on the smile's direction).
constexpr double kClearPeakRise = 0.1;
struct StrengthPeak {
  double median = 0, peak = 0;
  size_t peak_index = 0, first = 0, last = 0;
  bool clear = false;  // peak − median ≥ kClearPeakRise
};
StrengthPeak find_strength_peak(const std::vector<double>& values);

// Weight of an eased edit at `frame` over [first, last]: 0 outside, rising smoothly to 1
// over `ease` frames at each end that lies inside [shot_first, shot_last].
double ease_weight(int frame, int first, int last, int ease, int shot_first, int shot_last);

}  // namespace mien
