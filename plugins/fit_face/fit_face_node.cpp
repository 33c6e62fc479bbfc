// org.mien.FitFace: the joint fit of Algorithm 1 (one identity for the shot, temporally
// smooth expressions, a pose per frame), the node form of `mien fit`. The "Fit" button fits
// the landmark file (Track Landmarks) with the model and writes the fit sidecar atomically;
// rendering reads the sidecar and draws the fit over Source: the fitted mesh, each
// landmark's fitted vertex against its tracked point, the jaw line's silhouette matches.
#include <cmath>
#include <filesystem>
#include <memory>

#include "mien/base/cache_paths.hpp"
#include "mien/base/error.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/ofx/analyse.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/progress.hpp"
#include "mien/ofx/sidecar_cache.hpp"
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
constexpr const char* sigma = "sigma";
constexpr const char* lambda_identity = "lambda_identity";
constexpr const char* lambda_expression = "lambda_expression";
constexpr const char* lambda_velocity = "lambda_velocity";
constexpr const char* lambda_acceleration = "lambda_acceleration";
constexpr const char* landmark_bias_px = "landmark_bias_px";
constexpr const char* smoothing = "smoothing";
constexpr const char* huber_sigmas = "huber_sigmas";
constexpr const char* contours = "contours";
constexpr const char* contour_settle_iterations = "contour_settle_iterations";
constexpr const char* iterations = "iterations";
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

// The choices of the contour parameter, in core's enum order.
const std::vector<std::string>& contour_options() {
  static const std::vector<std::string> options =
      enum_options({mien::ContourRule::chain, mien::ContourRule::visible, mien::ContourRule::fixed},
                   mien::contour_rule_name);
  return options;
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
        sigma_(handle, param::sigma),
        lambda_identity_(handle, param::lambda_identity),
        lambda_expression_(handle, param::lambda_expression),
        lambda_velocity_(handle, param::lambda_velocity),
        lambda_acceleration_(handle, param::lambda_acceleration),
        landmark_bias_(handle, param::landmark_bias_px),
        huber_(handle, param::huber_sigmas),
        contours_(handle, param::contours),
        smoothing_(handle, param::smoothing),
        contour_settle_(handle, param::contour_settle_iterations),
        iterations_(handle, param::iterations),
        show_overlay_(handle, param::show_overlay),
        revision_(handle, param::revision) {}

  void changed_param(const std::string& name, const std::string& reason, double time) override {
    if (!pressed(name, reason, kFitButton)) return;
    const std::string landmarks = landmarks_file_.value(time), out = fit_file_.value(time);
    if (landmarks.empty()) throw mien::Error({{}, {}, param::landmarks_file}, "choose the landmark file (Track Landmarks writes it)");
    if (out.empty()) throw mien::Error({{}, {}, param::fit_file}, "choose the fit file to write");
    mien::FitOptions options = mien::default_fit_options(mien::FitMethod::joint);
    options.landmark_sigma_px = sigma_.value(time);
    options.lambda_identity = lambda_identity_.value(time);
    options.lambda_expression = lambda_expression_.value(time);
    options.lambda_velocity = lambda_velocity_.value(time);
    options.lambda_acceleration = lambda_acceleration_.value(time);
    options.landmark_bias_px = landmark_bias_.value(time);
    options.huber_sigmas = huber_.value(time);
    options.contour_rule = static_cast<mien::ContourRule>(contours_.value(time));
    options.contour_settle_iterations = contour_settle_.value(time);
    options.max_iterations = iterations_.value(time);
    const std::string model_path = model_path_at(time);
    const auto model = mien::shared_face_model(model_path);
    // auto ignores the λ velocity and acceleration params: it chooses them (the choice is in
    // the fit file's options, "smoothing").
    const auto smoothing = static_cast<mien::SmoothingMode>(smoothing_.value(time));
    Progress progress(handle(), smoothing == mien::SmoothingMode::automatic ? "Choosing the smoothing, then fitting"
                                                                             : "Fitting the face");
    const mien::FitStageResult fit = mien::fit_landmarks_file(
        *model, model_path, landmarks, options,
        [&](int iteration, int cap, double) { return progress.update(static_cast<double>(iteration) / cap); },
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
    if (fit->termination == mien::fit_termination_name(mien::FitTermination::iteration_cap))
      set_persistent_message(handle(), kOfxMessageWarning,
                             "The fit stopped at its iteration cap before converging (" + fit->stop_reason +
                                 "): raise Iterations and fit again if the overlay looks off.");
    if (!show_overlay_.value(args.time)) return;
    const int t = static_cast<int>(args.time);
    if (t < fit->first_frame || t > fit->last_frame) return;
    const mien::FitFrame& frame = fit->frames[static_cast<size_t>(t - fit->first_frame)];
    std::shared_ptr<const mien::LandmarkTrack> track;
    if (const std::string landmarks = landmarks_file_.value(args.time); !landmarks.empty() && std::filesystem::exists(landmarks))
      track = tracks_.get(landmarks);
    mien::OverlayTransform transform;
    transform.scale_x = args.render_scale.x;
    transform.scale_y = args.render_scale.y;
    mien::draw_fit_overlay(out, roi, *model, *fit, frame, track ? track->find(t) : nullptr,
                           track ? track->point_count : 68, transform);
  }

 private:
  std::string model_path_at(double time) const {
    const std::string name = model_file_.value(time);
    return mien::resolve_model_path(name.empty() ? "default" : name);
  }

  Clip source_, output_;
  StringParam landmarks_file_, fit_file_, model_file_;
  DoubleParam sigma_, lambda_identity_, lambda_expression_, lambda_velocity_, lambda_acceleration_, landmark_bias_,
      huber_;
  ChoiceParam contours_, smoothing_;
  IntParam contour_settle_, iterations_;
  BoolParam show_overlay_;
  IntParam revision_;
  SidecarCache<mien::FitSidecar> fits_{[](const std::string& path) { return mien::read_fit_sidecar(path); }};
  SidecarCache<mien::LandmarkTrack> tracks_{[](const std::string& path) { return mien::read_landmark_track(path); }};
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  const mien::FitOptions defaults = mien::default_fit_options(mien::FitMethod::joint);
  define_sidecar_param(params, param::landmarks_file, "Landmark file", "the shot's landmarks (Track Landmarks, mien track)");
  params.define_string(param::fit_file, "Fit file", "", kOfxParamStringIsFilePath, "where Fit writes the fit (JSON)")
      .set_int(kOfxParamPropStringFilePathExists, 0);  // a file to write
  params.define_string(param::model_file, "Model file", "", kOfxParamStringIsFilePath,
                       "the face model (.mienmodel); empty: the cache's default model");
  params.define_double(param::sigma, "Landmark noise (px)", defaults.landmark_sigma_px, 1e-6, 1e6,
                       "the landmarks' noise in pixels; the λ's scale with its square");
  params.define_double(param::lambda_identity, "λ identity", defaults.lambda_identity, 0, 1e12, "prior on the identity (Eq. 7)");
  params.define_double(param::lambda_expression, "λ expression", defaults.lambda_expression, 0, 1e12, "prior on each expression");
  params.define_double(param::lambda_velocity, "λ velocity", defaults.lambda_velocity, 0, 1e12,
                       "smoothness of the expressions in time: first differences (λ1)");
  params.define_double(param::lambda_acceleration, "λ acceleration", defaults.lambda_acceleration, 0, 1e12,
                       "smoothness in time: second differences (λ2); lower both for fast speech");
  params.define_double(param::landmark_bias_px, "Systematic error (px)", defaults.landmark_bias_px, 0, 100,
                       "the landmarks' error that repeats in every frame: the identity prior counts it once per "
                       "frame, so a long shot's identity stays a plausible face; 0 for synthetic shots");
  params.define_choice(param::smoothing, "Smoothing", smoothing_options(), static_cast<int>(mien::SmoothingMode::given),
                       "the temporal λ's: the two above (default), or chosen for this shot by held-out mouth "
                       "landmarks (auto: a search of a few seconds before the fit; λ velocity and acceleration "
                       "are then ignored, the choice is written to the fit file)");
  params.define_double(param::huber_sigmas, "Robust width (σ)", defaults.huber_sigmas, 0, 100,
                       "Huber loss width in units of the noise; 0: least squares");
  params.define_choice(param::contours, "Jaw-line matching", contour_options(), static_cast<int>(defaults.contour_rule),
                       "how jaw landmarks find their vertex: among the whole jaw chain of their side (chain), only "
                       "vertices facing the camera (visible), or fixed vertices (fixed)");
  params.define_int(param::contour_settle_iterations, "Settle jaw after", defaults.contour_settle_iterations, 0, 100000,
                    "iterations after which the jaw landmarks keep their vertices (0: re-matched every iteration)");
  params.define_int(param::iterations, "Iterations", defaults.max_iterations, 1, 100000, "the fit's iteration cap");
  params.define_bool(param::show_overlay, "Show fit", true, "draw the fit over Source");
  define_analyse_button(params, kFitButton, "Fit", "fit the landmark file and write the fit file");
  params.define_int(param::revision, "Revision", 0, 0, 1 << 30, "how many times Fit has run")
      .set_int(kOfxParamPropEnabled, 0);
}

PluginDefinition fit_face_definition() {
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

}  // namespace

MIEN_OFX_BUNDLE(fit_face_definition)
