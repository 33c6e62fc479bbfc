#include "mien/edit/expression_edit.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "base/json_fields.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/image/frame_sequence.hpp"

namespace mien {
namespace {

using json_fields::Fields;
using json_fields::Json;

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

void read_range(const Json& record, const Fields& fields, const std::string& at,
                ExpressionEdit& edit, bool required) {
  if (!fields.has(record, "frames")) {
    if (required) fields.fail(at + ".frames", "missing");
    return;
  }
  const std::string text = fields.text(record, "frames", at);
  std::vector<int> frames;
  try {
    frames = parse_frame_range(text);
  } catch (const Error& error) {
    fields.fail(at + ".frames", error.message());
  }
  if (frames.back() - frames.front() + 1 != static_cast<int>(frames.size()))
    fields.fail(at + ".frames", "'" + text + "' must be one run FIRST-LAST");
  edit.first_frame = frames.front();
  edit.last_frame = frames.back();
}

const Eigen::VectorXd& beta_at(const FitSidecar& fit, int frame, const std::string& field) {
  if (frame < fit.first_frame || frame > fit.last_frame)
    throw Error({{}, frame, field},
                "frame " + std::to_string(frame) + " lies outside the fit's frames " +
                    std::to_string(fit.first_frame) + "-" + std::to_string(fit.last_frame));
  const FitFrame& at = fit.frames[frame - fit.first_frame];
  if (at.pose_interpolated)
    throw Error({{}, frame, field},
                "frame " + std::to_string(frame) +
                    " has no landmarks (its pose and expression are interpolated from its "
                    "neighbours): choose a tracked frame");
  return at.beta;
}

}  // namespace

namespace {

Eigen::MatrixXd named_deltas(const FaceModel& model) {
  Eigen::MatrixXd all(model.expression_modes(),
                      static_cast<Eigen::Index>(model.expression_names().size()));
  for (Eigen::Index k = 0; k < all.cols(); ++k)
    all.col(k) = model.named_expression(static_cast<int>(k)) - model.neutral_expression();
  return all;
}

}  // namespace

Eigen::VectorXd named_expression_weights(const FaceModel& model, const Eigen::VectorXd& beta) {
  return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(named_deltas(model))
      .solve(beta - model.neutral_expression());
}

double expression_strength(const FaceModel& model, const Eigen::VectorXd& beta,
                           const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, double>> mix;
  for (const std::string& name : names) mix.emplace_back(name, 1.0);
  const Eigen::VectorXd direction = model.mix_expressions(mix) - model.neutral_expression();
  return (beta - model.neutral_expression()).dot(direction) / direction.squaredNorm();
}

std::vector<std::string> parse_expression_names(const std::string& list,
                                                const std::string& option) {
  std::vector<std::string> names;
  for (size_t start = 0; start <= list.size();) {
    const size_t end = std::min(list.find_first_of("+,", start), list.size());
    names.push_back(list.substr(start, end - start));
    if (names.back().empty())
      throw Error({{}, {}, option}, "'" + list + "' has an empty expression name (write a+b)");
    start = end + 1;
  }
  return names;
}

StrengthPeak find_strength_peak(const std::vector<double>& values) {
  if (values.empty()) throw Error({{}, {}, "strength"}, "no frames to find a peak in");
  std::vector<double> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  StrengthPeak p;
  p.median = sorted[sorted.size() / 2];
  p.peak_index =
      static_cast<size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  p.peak = values[p.peak_index];
  p.clear = p.peak - p.median >= kClearPeakRise;
  const double half_way = 0.5 * (p.median + p.peak);
  p.first = p.last = p.peak_index;
  while (p.first > 0 && values[p.first - 1] > half_way) --p.first;
  while (p.last + 1 < values.size() && values[p.last + 1] > half_way) ++p.last;
  return p;
}

int shot_neutral_frame(const FitSidecar& fit, const FaceModel& model,
                       const std::vector<std::string>& components) {
  std::vector<std::pair<double, int>> scored;  // (score, frame), frames with landmarks
  for (const FitFrame& frame : fit.frames) {
    if (frame.pose_interpolated) continue;
    scored.emplace_back(components.empty() ? (frame.beta - model.neutral_expression()).squaredNorm()
                                           : expression_strength(model, frame.beta, components),
                        frame.frame);
  }
  if (scored.empty())
    throw Error({{}, {}, "neutral"}, "no frame of the fit has landmarks to take a neutral from");
  // Ties go to the earliest frame (pairs sort by score, then frame).
  std::sort(scored.begin(), scored.end());
  if (components.empty()) return scored.front().second;
  return scored[static_cast<size_t>(kNeutralPercentile * static_cast<double>(scored.size() - 1))]
      .second;
}

double ease_weight(int frame, int first, int last, int ease, int shot_first, int shot_last) {
  if (frame < first || frame > last) return 0.0;
  double w = 1.0;
  if (ease > 0 && first > shot_first)
    w = std::min(w, smoothstep((frame - first + 1.0) / (ease + 1.0)));
  if (ease > 0 && last < shot_last)
    w = std::min(w, smoothstep((last - frame + 1.0) / (ease + 1.0)));
  return w;
}

EditSpec parse_edit_spec(const std::string& text, const std::string& name) {
  const Json root = json_fields::parse_text(text, name);
  const Fields fields(name);
  fields.expect_schema(root, "mien.edit", 1);
  EditSpec spec;
  if (fields.has(root, "ease_frames")) {
    spec.ease_frames = fields.integer(root, "ease_frames", "");
    // As retime --ease: 2e9 was accepted and silently made the edit ease over the whole shot.
    if (spec.ease_frames < 0 || spec.ease_frames > 100000)
      fields.fail("ease_frames", "must be 0 to 100000 frames");
  }
  const Json& edits = fields.array(root, "edits", "");
  if (edits.empty()) fields.fail("edits", "holds no edit");
  for (size_t i = 0; i < edits.size(); ++i) {
    const std::string at = Fields::index("edits", i);
    const Json& record = edits[i];
    ExpressionEdit edit;
    const std::string type = fields.text(record, "type", at);
    if (type == "magnitude") {
      edit.kind = ExpressionEdit::Kind::magnitude;
      edit.alpha = fields.number(record, "alpha", at);
      read_range(record, fields, at, edit, false);
      if (fields.has(record, "neutral_frame"))
        edit.neutral_frame = fields.integer(record, "neutral_frame", at);
      if (fields.has(record, "neutral")) {
        const std::string neutral = fields.text(record, "neutral", at);
        if (neutral != "shot" && neutral != "model")
          fields.fail(at + ".neutral", "'" + neutral + "' is not one of shot, model");
        if (edit.neutral_frame)
          fields.fail(at + ".neutral", "give either neutral or neutral_frame, not both");
        edit.model_neutral = neutral == "model";
      }
      if (fields.has(record, "components")) {
        const Json& list = fields.array(record, "components", at);
        for (size_t k = 0; k < list.size(); ++k) {
          if (!list[k].is_string())
            fields.fail(Fields::index(at + ".components", k), "expected an expression name");
          edit.components.push_back(list[k].get<std::string>());
        }
      }
    } else if (type == "replace") {
      edit.kind = ExpressionEdit::Kind::replace;
      read_range(record, fields, at, edit, true);
      if (fields.has(record, "key_frame")) edit.key_frame = fields.integer(record, "key_frame", at);
    } else if (type == "identity") {
      edit.kind = ExpressionEdit::Kind::identity;
      edit.alpha = fields.number(record, "alpha", at);
      const bool training = fields.has(record, "training_identity"),
                 other = fields.has(record, "fit");
      if (training == other) fields.fail(at, "give exactly one of training_identity or fit");
      if (training) edit.training_identity = fields.integer(record, "training_identity", at);
      if (other) edit.identity_fit = fields.text(record, "fit", at);
    } else {
      fields.fail(at + ".type", "'" + type + "' is not one of magnitude, replace, identity");
    }
    spec.edits.push_back(edit);
  }
  return spec;
}

EditSpec read_edit_spec(const std::string& path) {
  return parse_edit_spec(read_text_file(path), path);
}

void load_identity_fits(EditSpec& spec, const FaceModel& model) {
  for (ExpressionEdit& edit : spec.edits) {
    if (edit.kind != ExpressionEdit::Kind::identity || edit.identity_fit.empty()) continue;
    const FitSidecar other = read_fit_sidecar(edit.identity_fit);
    check_fit_matches_model(other, model, edit.identity_fit);
    edit.identity_fit_gamma = other.gamma;
  }
}

EditedShot apply_edits(const EditSpec& spec, const FitSidecar& fit, const FaceModel& model) {
  EditedShot out;
  for (const FitFrame& frame : fit.frames) out.target_beta.push_back(frame.beta);
  out.target_gamma = fit.gamma;
  out.neutral_frames.assign(spec.edits.size(), std::nullopt);
  const int shot_first = fit.first_frame, shot_last = fit.last_frame;

  for (size_t e = 0; e < spec.edits.size(); ++e) {
    const ExpressionEdit& edit = spec.edits[e];
    const int first = edit.first_frame.value_or(shot_first),
              last = edit.last_frame.value_or(shot_last);
    if (first < shot_first || last > shot_last)
      throw Error({{}, first < shot_first ? first : last, "frames"},
                  "the edit's range " + std::to_string(first) + "-" + std::to_string(last) +
                      " leaves the fit's frames " + std::to_string(shot_first) + "-" +
                      std::to_string(shot_last));
    if (edit.kind == ExpressionEdit::Kind::magnitude) {
      if (!edit.model_neutral)
        out.neutral_frames[e] = edit.neutral_frame
                                    ? *edit.neutral_frame
                                    : shot_neutral_frame(fit, model, edit.components);
      const Eigen::VectorXd neutral = out.neutral_frames[e]
                                          ? beta_at(fit, *out.neutral_frames[e], "neutral_frame")
                                          : model.neutral_expression();
      // Named components: the change from the neutral written as a mix of the named
      // expressions' changes (minimum-norm least squares), and only those scaled.
      Eigen::MatrixXd named;
      if (!edit.components.empty()) {
        named.resize(model.expression_modes(), static_cast<Eigen::Index>(edit.components.size()));
        for (size_t k = 0; k < edit.components.size(); ++k)
          named.col(static_cast<Eigen::Index>(k)) =
              model.named_expression(edit.components[k]) - model.neutral_expression();
      }
      const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(
          named_deltas(model));
      for (int frame = first; frame <= last; ++frame) {
        Eigen::VectorXd& beta = out.target_beta[frame - shot_first];
        Eigen::VectorXd edited;
        if (edit.components.empty()) {
          edited = beta + (edit.alpha - 1.0) * (beta - neutral);  // Eq. 25, exact at α = 1
        } else {
          const Eigen::VectorXd mix = decomposition.solve(beta - neutral);
          edited = beta;
          for (size_t k = 0; k < edit.components.size(); ++k) {
            const auto& names = model.expression_names();
            const Eigen::Index index =
                std::find(names.begin(), names.end(), edit.components[k]) - names.begin();
            edited += (edit.alpha - 1.0) * mix(index) * named.col(static_cast<Eigen::Index>(k));
          }
        }
        const double w = ease_weight(frame, first, last, spec.ease_frames, shot_first, shot_last);
        beta = beta + w * (edited - beta);
      }
    } else if (edit.kind == ExpressionEdit::Kind::replace) {
      // The boundaries are the frames just outside the range (or the range's own ends at the
      // shot's ends); interpolation starts and ends on them, so nothing pops.
      const Eigen::VectorXd before = out.target_beta[std::max(first - 1, shot_first) - shot_first];
      const Eigen::VectorXd after = out.target_beta[std::min(last + 1, shot_last) - shot_first];
      const double start = first - 1, end = last + 1;
      if (edit.key_frame) {
        const Eigen::VectorXd key = beta_at(fit, *edit.key_frame, "key_frame");
        const double centre = 0.5 * (first + last);
        for (int frame = first; frame <= last; ++frame) {
          const double u =
              frame <= centre ? (frame - start) / (centre - start) : (end - frame) / (end - centre);
          const Eigen::VectorXd& side = frame <= centre ? before : after;
          out.target_beta[frame - shot_first] = side + u * (key - side);
        }
      } else {
        for (int frame = first; frame <= last; ++frame) {
          const double u = (frame - start) / (end - start);
          out.target_beta[frame - shot_first] = before + u * (after - before);
        }
      }
    } else {
      Eigen::VectorXd goal;
      if (edit.training_identity) {
        goal = model.training_identity(*edit.training_identity);
      } else {
        if (edit.identity_fit_gamma.size() != model.identity_modes())
          throw Error({edit.identity_fit, std::nullopt, "fit"},
                      "the identity edit's fit was not read (load_identity_fits reads it)");
        goal = edit.identity_fit_gamma;
      }
      out.target_gamma = out.target_gamma + edit.alpha * (goal - out.target_gamma);
    }
  }
  return out;
}

}  // namespace mien
