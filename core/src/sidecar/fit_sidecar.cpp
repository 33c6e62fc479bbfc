#include "mien/sidecar/fit_sidecar.hpp"

#include <algorithm>

#include "base/json_fields.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "sidecar/file_reference_json.hpp"
#include "sidecar/model_reference_json.hpp"

namespace mien {
namespace {

using json_fields::Fields;
using json_fields::Json;
using json_fields::vector_json;

constexpr const char* kSchema = kFitSidecarSchema;
constexpr int kVersion = 1;

// Options are free-form to this layer (the fitter owns their meaning), but they must be
// an object of finite numbers, strings, booleans and nested objects or lists of them.
void check_options(const Json& value, const Fields& fields, const std::string& path) {
  if (value.is_number()) {
    fields.number(value, path);
  } else if (value.is_null()) {
    fields.fail(path, "is null");
  } else if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it)
      check_options(it.value(), fields, path + "." + it.key());
  } else if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i)
      check_options(value[i], fields, Fields::index(path, i));
  }
}

// Coefficients are a few units at most (a full smile is about 7 in the default model, 1 in
// the additive one); beyond ±1e6 they are not a fit's, and squaring them overflows later
// (β of 1e308 printed nan and failed in the DTW with a misleading message).
constexpr double kMaxCoefficient = 1e6;

void check_coefficients(const Eigen::VectorXd& values, const Fields& fields,
                        const std::string& path) {
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if (std::abs(values(k)) > kMaxCoefficient)
      fields.fail(
          Fields::index(path, static_cast<size_t>(k)),
          "is " + std::to_string(values(k)) + ", beyond the ±1e6 a fit's coefficients stay within");
}

}  // namespace

FitSidecar read_fit_sidecar(const std::string& path) {
  return parse_fit_sidecar(read_text_file(path), path);
}

FitSidecar parse_fit_sidecar(const std::string& text, const std::string& path) {
  const Json root = json_fields::parse_text(text, path);
  const Fields fields(path);
  fields.expect_schema(root, kSchema, kVersion);
  FitSidecar fit;
  fit.model = read_model_reference(fields, root);
  fit.landmarks = read_file_reference(fields, root, "landmarks");
  const std::vector<int> range = fields.integers(root, "frame_range", "", 2);
  const std::vector<int> size = fields.integers(root, "image_size", "", 2);
  if (size[0] < 1 || size[1] < 1 || size[0] > 1'000'000 || size[1] > 1'000'000)
    fields.fail("image_size", "must be two whole numbers from 1 to 1000000");
  fit.first_frame = range[0];
  fit.last_frame = range[1];
  fit.image_width = size[0];
  fit.image_height = size[1];
  if (fit.last_frame < fit.first_frame) fields.fail("frame_range", "runs backwards");
  if (fields.has(root, "pixel_aspect")) {
    fit.pixel_aspect = fields.number(root, "pixel_aspect", "");
    require_valid_pixel_aspect(fit.pixel_aspect, {path, {}, "pixel_aspect"});
  }
  if (fields.has(root, "frame_rate")) {
    fit.frame_rate = fields.number(root, "frame_rate", "");
    require_valid_frame_rate(*fit.frame_rate, {path, {}, "frame_rate"});
  }
  fit.options = fields.member(root, "options", "");
  if (!fit.options.is_object()) fields.fail("options", "expected an object");
  check_options(fit.options, fields, "options");
  fit.gamma = fields.vector(root, "gamma", "", fit.model.identity_modes);
  check_coefficients(fit.gamma, fields, "gamma");
  fit.stop_reason = fields.text(root, "stop_reason", "");
  // Optional (sidecars before it have none): fit_termination_name()'s words.
  if (fields.has(root, "termination")) {
    fit.termination = fields.text(root, "termination", "");
    static const char* const kKnown[] = {"converged", "tolerance", "iteration_cap", "cancelled",
                                         "per_frame"};
    if (std::find(std::begin(kKnown), std::end(kKnown), fit.termination) == std::end(kKnown))
      fields.fail("termination", "'" + fit.termination + "' is not a termination the fit gives");
  }

  const Json& frames = fields.array(root, "frames", "");
  // In 64 bits: frame numbers span ±2e9, so their difference can leave int.
  const int64_t expected = static_cast<int64_t>(fit.last_frame) - fit.first_frame + 1;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string at = Fields::index("frames", i);
    FitFrame frame;
    frame.frame = fields.integer(frames[i], "frame", at);
    const Fields in_frame = fields.at_frame(frame.frame);
    if (frame.frame < fit.first_frame || frame.frame > fit.last_frame)
      in_frame.fail(at + ".frame", "lies outside frame_range " + std::to_string(fit.first_frame) +
                                       "-" + std::to_string(fit.last_frame));
    const int wanted = fit.first_frame + static_cast<int>(i);
    if (frame.frame != wanted)
      in_frame.fail(at + ".frame", frame.frame < wanted
                                       ? "appears twice or out of order"
                                       : "follows frame " + std::to_string(wanted - 1) +
                                             ": frame " + std::to_string(wanted) + " is missing");
    frame.beta = in_frame.vector(frames[i], "beta", at, fit.model.expression_modes);
    check_coefficients(frame.beta, in_frame, at + ".beta");
    const Json& pose = in_frame.member(frames[i], "pose", at);
    const std::string pose_at = at + ".pose";
    frame.pose.pitch_degrees = in_frame.number(pose, "pitch_degrees", pose_at);
    frame.pose.yaw_degrees = in_frame.number(pose, "yaw_degrees", pose_at);
    frame.pose.roll_degrees = in_frame.number(pose, "roll_degrees", pose_at);
    frame.pose.scale = in_frame.number(pose, "scale", pose_at);
    if (frame.pose.scale <= 0) in_frame.fail(pose_at + ".scale", "must be positive");
    frame.pose.translation = in_frame.vector(pose, "translation", pose_at, 2);
    frame.pose.pixel_aspect = fit.pixel_aspect;  // the file states it once, for every pose
    frame.residual_px = in_frame.number(frames[i], "residual_px", at);
    frame.pose_interpolated = in_frame.boolean(frames[i], "pose_interpolated", at);
    if (fields.has(frames[i], "landmark_vertices")) {
      const Json& list = in_frame.array(frames[i], "landmark_vertices", at);
      if (list.size() != 68 && list.size() != 66)
        in_frame.fail(at + ".landmark_vertices", "holds " + std::to_string(list.size()) +
                                                     " vertices, not one per landmark (68 or 66)");
      frame.landmark_vertices =
          in_frame.integers(frames[i], "landmark_vertices", at, static_cast<int>(list.size()));
      for (size_t k = 0; k < list.size(); ++k)
        if (frame.landmark_vertices[k] < 0)
          in_frame.fail(Fields::index(at + ".landmark_vertices", k), "is negative: not a vertex id");
    }
    if (frames[i].contains("gamma")) {
      frame.gamma = in_frame.vector(frames[i], "gamma", at, fit.model.identity_modes);
      check_coefficients(frame.gamma, in_frame, at + ".gamma");
    }
    fit.frames.push_back(std::move(frame));
  }
  if (static_cast<int64_t>(fit.frames.size()) != expected)
    fields.fail("frames", "holds " + std::to_string(fit.frames.size()) +
                              " frames, frame_range needs " + std::to_string(expected));

  const Json& energies = fields.array(root, "energies", "");
  for (size_t i = 0; i < energies.size(); ++i) {
    const std::string at = Fields::index("energies", i);
    EnergyRecord record;
    record.iteration = fields.integer(energies[i], "iteration", at);
    record.step = fields.text(energies[i], "step", at);
    record.total = fields.number(energies[i], "total", at);
    record.fitting = fields.number(energies[i], "fitting", at);
    record.identity_prior = fields.number(energies[i], "identity_prior", at);
    record.expression_prior = fields.number(energies[i], "expression_prior", at);
    record.temporal = fields.number(energies[i], "temporal", at);
    fit.energies.push_back(record);
  }
  return fit;
}

void write_fit_sidecar(const std::string& path, const FitSidecar& fit) {
  auto finite = [&](bool ok, std::optional<int> frame, const std::string& field) {
    if (!ok) throw Error({path, frame, field}, "holds a NaN or infinite value");
  };
  require_valid_pixel_aspect(fit.pixel_aspect, {path, {}, "pixel_aspect"});
  if (fit.frame_rate) require_valid_frame_rate(*fit.frame_rate, {path, {}, "frame_rate"});
  finite(fit.gamma.allFinite(), {}, "gamma");
  Json frames = Json::array();
  for (const FitFrame& f : fit.frames) {
    finite(f.beta.allFinite(), f.frame, "beta");
    const Pose& p = f.pose;
    finite(
        std::isfinite(p.pitch_degrees + p.yaw_degrees + p.roll_degrees + p.scale + f.residual_px) &&
            p.translation.allFinite(),
        f.frame, "pose");
    // The file states one aspect for all poses: a pose of another would not read back.
    if (p.pixel_aspect != fit.pixel_aspect)
      throw Error({path, f.frame, "pose"},
                  "has pixel aspect " + std::to_string(p.pixel_aspect) + ", the fit states " +
                      std::to_string(fit.pixel_aspect));
    Json frame = {{"frame", f.frame},
                  {"beta", vector_json(f.beta)},
                  {"pose",
                   {{"pitch_degrees", p.pitch_degrees},
                    {"yaw_degrees", p.yaw_degrees},
                    {"roll_degrees", p.roll_degrees},
                    {"scale", p.scale},
                    {"translation", {p.translation.x(), p.translation.y()}}}},
                  {"residual_px", f.residual_px},
                  {"pose_interpolated", f.pose_interpolated}};
    if (f.gamma.size() > 0) {
      finite(f.gamma.allFinite(), f.frame, "gamma");
      frame["gamma"] = vector_json(f.gamma);
    }
    if (!f.landmark_vertices.empty()) frame["landmark_vertices"] = f.landmark_vertices;
    frames.push_back(std::move(frame));
  }
  Json energies = Json::array();
  for (const EnergyRecord& e : fit.energies) {
    finite(std::isfinite(e.total + e.fitting + e.identity_prior + e.expression_prior + e.temporal),
           {}, "energies");
    energies.push_back({{"iteration", e.iteration},
                        {"step", e.step},
                        {"total", e.total},
                        {"fitting", e.fitting},
                        {"identity_prior", e.identity_prior},
                        {"expression_prior", e.expression_prior},
                        {"temporal", e.temporal}});
  }
  Json root = {{"schema", kSchema},
               {"version", kVersion},
               {"model", model_reference_json(fit.model)},
               {"landmarks", file_reference_json(fit.landmarks)},
               {"frame_range", {fit.first_frame, fit.last_frame}},
               {"image_size", {fit.image_width, fit.image_height}},
               {"options", fit.options},
               {"gamma", vector_json(fit.gamma)},
               {"stop_reason", fit.stop_reason},
               {"frames", frames},
               {"energies", energies}};
  if (!fit.termination.empty()) root["termination"] = fit.termination;
  if (fit.pixel_aspect != 1) root["pixel_aspect"] = fit.pixel_aspect;  // square: as before
  if (fit.frame_rate) root["frame_rate"] = *fit.frame_rate;            // unknown: as before
  write_file_atomic(path, root.dump(1) + "\n");
}

void check_fit_matches_model(const FitSidecar& fit, const FaceModel& model,
                             const std::string& path) {
  if (!fit.model.is(model))
    throw Error({path, {}, "model.checksum"},
                "the fit was made with model " + fit.model.describe() +
                    ", not with the model given " + ModelReference::of(model, "").describe() +
                    "; fit the shot again with this model");
}

}  // namespace mien
