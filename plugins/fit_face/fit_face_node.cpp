// org.mien.FitFace: the joint fit of Algorithm 1 (one identity for the shot, temporally
// smooth expressions, a pose per frame), the node form of `mien fit`. The "Fit" button fits
// the landmark file (Track Landmarks) with the model and writes the fit sidecar atomically;
// rendering reads the sidecar and draws the fit over Source: the fitted mesh, each
// landmark's fitted vertex against its tracked point, the jaw line's silhouette matches.
#include "nodes.hpp"

#include <cmath>
#include <filesystem>
#include <memory>

#include "mien/base/cache_paths.hpp"
#include "mien/base/error.hpp"
#include "mien/fit/fit_option_table.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/ofx/analyse.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/ofx/output_file.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/progress.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/ofx/source_copy.hpp"
#include "mien/review/overlay.hpp"
#include "mien/stage/fit_stage.hpp"

namespace {

using namespace mien::ofx;

// The parameters' names, as hosts, graphs and project files know them: each spelled once.
namespace param {
constexpr const char* landmarks_file = "landmarks_file";
constexpr const char* fit_file = "fit_file";
constexpr const char* model_file = "model_file";
// The fit's own options are parameters by fit_option_table()'s names.
constexpr const char* smoothing = "smoothing";
constexpr const char* show_overlay = "show_overlay";
constexpr const char* revision = "revision";
}  // namespace param

constexpr const char* kIdentifier = "org.mien.FitFace";
constexpr const char* kFitButton = "fit";
constexpr const char* kDescription =
    "Fit Face: fits the multilinear face model to the landmark file of the shot (Track "
    "Landmarks) by the joint fit of Yang et al. 2012 (Algorithm 1): one identity for the whole "
    "shot, an expression and a weak-perspective pose per frame, the expressions kept smooth in "
    "time. Press Fit to write the fit file (JSON), which Retime DTW, Expression Flow and "
    "Boundary Blend read. The output is Source with the fit drawn over it: the fitted mesh "
    "(grey), each landmark's fitted vertex (blue; jaw-line matches orange) joined to its tracked "
    "point by a red residual line. A warning stays on the node when the fit stopped at its "
    "iteration cap; a fit older than its landmark file is an error (fit again).";

// The choices of the smoothing parameter, in core's enum order.
const std::vector<std::string>& smoothing_options() {
  static const std::vector<std::string> options =
      enum_options({mien::SmoothingMode::given, mien::SmoothingMode::automatic}, mien::smoothing_mode_name);
  return options;
}

// The parameters that smoothing auto chooses: disabled while it is auto.
const std::vector<const char*>& chosen_by_auto_smoothing() {
  static const std::vector<const char*> names = {
      mien::find_option(mien::fit_option_table(), "lambda_velocity")->param_name(),
      mien::find_option(mien::fit_option_table(), "lambda_acceleration")->param_name()};
  return names;
}

class FitFace : public Effect {
 public:
  explicit FitFace(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        landmarks_file_(handle, param::landmarks_file),
        fit_file_(handle, param::fit_file),
        model_file_(handle, param::model_file),
        fit_options_(handle, mien::fit_option_table()),
        smoothing_(handle, param::smoothing),
        show_overlay_(handle, param::show_overlay),
        revision_(handle, param::revision),
        frame_offset_(handle) {
    enable_chosen_params(0);  // as the project left the smoothing
  }

  void changed_param(const std::string& name, const std::string& reason, double time) override {
    if (name == param::smoothing) enable_chosen_params(time);
    if (!pressed(name, reason, kFitButton)) return;
    const std::string landmarks = landmarks_file_.value(time), out = fit_file_.value(time);
    if (landmarks.empty()) throw mien::Error({{}, {}, param::landmarks_file}, "choose the landmark file (Track Landmarks writes it)");
    if (out.empty()) throw mien::Error({{}, {}, param::fit_file}, "choose the fit file to write");
    check_output_param(
        {{param::landmarks_file, landmarks}, {param::model_file, model_path_at(time)}},
        {param::fit_file, out}, mien::kFitSidecarSchema);
    const mien::FitOptions defaults = mien::default_fit_options(mien::FitMethod::joint);
    mien::FitOptions options = fit_options_.value(time, defaults);
    const auto smoothing = static_cast<mien::SmoothingMode>(smoothing_.value(time));
    // As `mien fit`: auto chooses λ1, λ2 around the defaults (the two parameters are disabled
    // then; the choice is in the fit file's options, "smoothing").
    if (smoothing == mien::SmoothingMode::automatic) {
      options.lambda_velocity = defaults.lambda_velocity;
      options.lambda_acceleration = defaults.lambda_acceleration;
    }
    const std::string model_path = model_path_at(time);
    const auto model = mien::shared_face_model(model_path);
    Progress progress(handle(), smoothing == mien::SmoothingMode::automatic ? "Choosing the smoothing, then fitting"
                                                                             : "Fitting the face");
    const mien::FitStageResult fit = mien::fit_landmarks_file(
        *model, model_path, landmarks, options,
        [&](const mien::ProgressStep& step) { return progress.update(step.fraction()); },
        smoothing);
    if (fit.result.termination == mien::FitTermination::cancelled) {
      post_message(handle(), kOfxMessageMessage, "Fit cancelled: the fit file was not changed.");
      return;
    }
    mien::write_fit_sidecar(out, fit.sidecar);
    revision_.set_value(revision_.value(time) + 1);
  }

  void render(const RenderArguments& args) override {
    const SourceCopy copy = copy_source_to_output(source_, output_, args, args.time);
    const mien::ImageView& out = copy.view;
    const mien::Rect& roi = copy.roi;
    const std::string fit_path = fit_file_.value(args.time);
    if (fit_path.empty() || !std::filesystem::exists(fit_path)) {
      set_persistent_message(handle(), kOfxMessageWarning, "Not fitted yet: choose a fit file and press Fit.");
      return;
    }
    const auto model = mien::shared_face_model(model_path_at(args.time));
    const auto fit = fits_.get(fit_path);
    mien::require_usable_fit(*fit, fit_path, *model);  // stale or another model's: an error
    if (mien::stopped_at_iteration_cap(*fit))
      set_persistent_message(handle(), kOfxMessageWarning,
                             "The fit stopped at its iteration cap before converging (" + fit->stop_reason +
                                 "): raise Iterations and fit again if the overlay looks off.");
    if (!show_overlay_.value(args.time)) return;
    const int t = frame_offset_.sidecar_frame(args.time);
    const mien::FitFrame* frame = fit->find(t);
    if (!frame) {
      if (!fit->frames.empty())
        warn_frame_not_in_sidecar(handle(), source_, args.time, t, fit->frames.front().frame,
                                  fit->frames.back().frame, "the fit file " + fit_path);
      return;
    }
    std::shared_ptr<const mien::LandmarkTrack> track;
    if (const std::string landmarks = landmarks_file_.value(args.time); !landmarks.empty() && std::filesystem::exists(landmarks))
      track = tracks_.get(landmarks);
    // The fit's full-resolution coordinates on the host's frame, at its render scale.
    const double to_frame =
        sidecar_to_frame_scale(copy.frame, fit->image_width, fit->image_height, fit_path);
    mien::OverlayTransform transform;
    transform.scale_x = copy.frame.render_scale.x * to_frame;
    transform.scale_y = copy.frame.render_scale.y * to_frame;
    mien::draw_fit_overlay(out, roi, *model, *fit, *frame, track ? track->find(t) : nullptr,
                           track ? track->point_count : 68, transform);
  }

 private:
  // The λ's smoothing auto chooses can be set only while it is off.
  void enable_chosen_params(double time) const {
    const bool given =
        static_cast<mien::SmoothingMode>(smoothing_.value(time)) == mien::SmoothingMode::given;
    for (const char* name : chosen_by_auto_smoothing())
      DoubleParam(handle(), name).set_enabled(given);
  }

  std::string model_path_at(double time) const {
    const std::string name = model_file_.value(time);
    return mien::resolve_model_path(name.empty() ? "default" : name);
  }

  Clip source_, output_;
  StringParam landmarks_file_, fit_file_, model_file_;
  OptionParams<mien::FitOptions> fit_options_;
  ChoiceParam smoothing_;
  BoolParam show_overlay_;
  IntParam revision_;
  FrameOffsetParam frame_offset_;
  SidecarCache<mien::FitSidecar> fits_{[](const std::string& path) { return mien::read_fit_sidecar(path); }};
  SidecarCache<mien::LandmarkTrack> tracks_{[](const std::string& path) { return mien::read_landmark_track(path); }};
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  define_sidecar_param(params, param::landmarks_file, "Landmark file", "the shot's landmarks (Track Landmarks, mien track)");
  params.define_string(param::fit_file, "Fit file", "", kOfxParamStringIsFilePath, "where Fit writes the fit (JSON)")
      .set_int(kOfxParamPropStringFilePathExists, 0);  // a file to write
  params.define_string(param::model_file, "Model file", "", kOfxParamStringIsFilePath,
                       "the face model (.mienmodel); empty: the cache's default model");
  define_option_params(params, mien::fit_option_table());
  params.define_choice(
      param::smoothing, "Smoothing", smoothing_options(),
      static_cast<int>(mien::SmoothingMode::given),
      "the temporal λ's: λ velocity and acceleration as set (default), or chosen for this shot by "
      "held-out mouth landmarks (auto: a search of a few seconds before the fit, the two λ's "
      "disabled; the choice is written to the fit file)");
  params.define_bool(param::show_overlay, "Show fit", true, "draw the fit over Source");
  define_frame_offset_param(params);
  define_analyse_button(params, kFitButton, "Fit", "fit the landmark file and write the fit file");
  params.define_int(param::revision, "Revision", 0, 0, 1 << 30, "how many times Fit has run")
      .set_int(kOfxParamPropEnabled, 0);
}

}  // namespace

PluginDefinition mien::ofx::fit_face_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Fit Face";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // the model and sidecar caches are locked
  p.supports_tiles = true;
  p.multi_resolution = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<FitFace>(handle); };
  return p;
}
