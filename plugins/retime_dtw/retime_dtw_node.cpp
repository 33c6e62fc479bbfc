// org.mien.RetimeDTW: the edit's target expressions and the DTW frame map t -> j (§4), the
// node form of `mien retime`. The edit comes from parameters (one magnitude, replacement or
// identity edit) or an edit file; the retime sidecar is written when the user changes them
// (the retime costs milliseconds) or presses Retime. Output at frame t is Source at source
// position s(t): at a whole frame an identity at another time, so hosts fetch that frame
// themselves; between two frames both interpolated by optical flow; frames outside the edit
// pass through.
#include "nodes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "mien/base/cache_paths.hpp"
#include "mien/base/error.hpp"
#include "mien/base/frame_cache.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/ofx/analyse.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/host_frame.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/ofx/output_file.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/ofx/source_copy.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/frame_interpolation.hpp"
#include "mien/stage/retime_stage.hpp"

namespace {

using namespace mien::ofx;

// The parameters' names, as hosts, graphs and project files know them: each spelled once.
namespace param {
constexpr const char* fit_file = "fit_file";
constexpr const char* retime_file = "retime_file";
constexpr const char* model_file = "model_file";
constexpr const char* edit = "edit";
constexpr const char* edit_file = "edit_file";
constexpr const char* alpha = "alpha";
constexpr const char* whole_shot = "whole_shot";
constexpr const char* first_frame = "first_frame";
constexpr const char* last_frame = "last_frame";
constexpr const char* neutral = "neutral";
constexpr const char* neutral_frame = "neutral_frame";
constexpr const char* components = "components";
constexpr const char* key_frame = "key_frame";
constexpr const char* training_identity = "training_identity";
constexpr const char* ease = "ease";
// The retime's own options are parameters by retime_option_table()'s names.
constexpr const char* revision = "revision";
}  // namespace param

constexpr const char* kIdentifier = "org.mien.RetimeDTW";
constexpr const char* kRetimeButton = "retime";
constexpr const char* kDescription =
    "Retime DTW: applies an expression edit to the fitted shot (Yang et al. 2012, §5: scale an "
    "expression by α — below 1 suppresses, above 1 exaggerates —, replace a marked section "
    "through a key frame's expression, or move the identity toward a training identity) and "
    "finds by dynamic time warping, for every frame t, the source frame j = map(t) whose face is "
    "closest to the edited one (§4). The retime file (JSON) is written when the edit changes or "
    "Retime is pressed; Expression Flow and Boundary Blend read it. The output at t is Source at "
    "map(t). Needs the fit file (Fit Face).";

// Edit kinds of the "edit" choice, in option order.
enum class EditSource { magnitude, replace, identity, file };
const std::vector<std::string> kEditOptions = {"magnitude (scale an expression)", "replace a section",
                                               "identity", "edit file"};
enum class NeutralChoice { shot, model, frame };
const std::vector<std::string> kNeutralOptions = {"a frame of the shot (automatic)", "the model's neutral",
                                                  "the neutral frame below"};

// Parameters that define the retime: a change rewrites the sidecar. The retime's options do
// too (defines_retime).
const char* const kEditParams[] = {param::fit_file,   param::retime_file,       param::model_file,
                                   param::edit,       param::edit_file,         param::alpha,
                                   param::whole_shot, param::first_frame,       param::last_frame,
                                   param::neutral,    param::neutral_frame,     param::components,
                                   param::key_frame,  param::training_identity, param::ease};

bool defines_retime(const std::string& name) {
  if (std::find(std::begin(kEditParams), std::end(kEditParams), name) != std::end(kEditParams))
    return true;
  for (const auto& d : mien::retime_option_table())
    if (name == d.param_name()) return true;
  return false;
}

const char* method_param() {
  return mien::find_option(mien::retime_option_table(), "retime_method")->param_name();
}

class RetimeDtw : public Effect {
 public:
  explicit RetimeDtw(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        fit_file_(handle, param::fit_file),
        retime_file_(handle, param::retime_file),
        model_file_(handle, param::model_file),
        edit_file_(handle, param::edit_file),
        components_(handle, param::components),
        edit_(handle, param::edit),
        method_(handle, method_param()),
        neutral_(handle, param::neutral),
        alpha_(handle, param::alpha),
        retime_options_(handle, mien::retime_option_table()),
        whole_shot_(handle, param::whole_shot),
        first_frame_(handle, param::first_frame),
        last_frame_(handle, param::last_frame),
        neutral_frame_(handle, param::neutral_frame),
        key_frame_(handle, param::key_frame),
        training_identity_(handle, param::training_identity),
        ease_(handle, param::ease),
        revision_(handle, param::revision),
        frame_offset_(handle) {
    enable_method_params(0);  // as the project left the method
  }

  void changed_param(const std::string& name, const std::string& reason, double time) override {
    if (name == method_param()) enable_method_params(time);
    const bool edited = reason == kOfxChangeUserEdited && defines_retime(name);
    if (!edited && !pressed(name, reason, kRetimeButton)) return;
    const std::string fit_path = fit_file_.value(time), out = retime_file_.value(time);
    if (fit_path.empty() || out.empty()) return;  // not set up yet: nothing to retime
    check_output_param({{param::fit_file, fit_path},
                        {param::model_file, model_path_at(time)},
                        {param::edit_file, edit_file_.value(time)}},
                       {param::retime_file, out}, mien::kRetimeSidecarSchema);
    const auto model = mien::shared_face_model(model_path_at(time));
    const mien::RetimeStageResult retime =
        mien::retime_fit_file(*model, fit_path, edit_at(time), options_at(time, fit_path));
    mien::write_retime_sidecar(out, retime.sidecar);
    revision_.set_value(revision_.value(time) + 1);
    // The rate assumed (neither the fit nor the host states one) or a limit clamped: said.
    for (const std::string& warning : retime.limits.warnings)
      post_message(handle(), kOfxMessageWarning, "Retime DTW: " + warning);
  }

  // Frame t shows Source at s(t). A whole source frame is an identity: the host fetches it
  // (no pixel copied here); between two frames it is rendered from both.
  std::optional<Identity> is_identity(const RenderArguments& args) override {
    const double s = source_time(args.time);
    if (s != std::floor(s)) return std::nullopt;
    return Identity{kOfxImageEffectSimpleSourceClipName, s};
  }

  void frames_needed(double time, FramesNeeded& needed) override {
    const double s = source_time(time);
    needed.add(kOfxImageEffectSimpleSourceClipName, std::floor(s), std::ceil(s));
  }

  // The interpolation's flows are planned over the whole frame whatever the window.
  void regions_of_interest(double time, const OfxRectD&, RegionsOfInterest& rois) override {
    rois.set(source_.name(), source_.region_of_definition(time));
  }

  // Between two source frames, both interpolated by optical flow as `mien blend` does
  // (frame_interpolation.hpp); a whole frame is copied, for hosts that render instead of
  // honouring the identity.
  void render(const RenderArguments& args) override {
    const double s = source_time(args.time);
    if (s == std::floor(s)) {
      copy_source_to_output(source_, output_, args, s);
      return;
    }
    const Image output = output_.fetch(args.time);
    const Image before = source_.fetch(std::floor(s)), after = source_.fetch(std::ceil(s));
    if (!output) throw mien::Error({}, "the host gave no output image");
    for (const auto& [image, at] : {std::pair{&before, std::floor(s)}, std::pair{&after, std::ceil(s)}})
      if (!*image)
        throw mien::Error({{}, static_cast<int>(at), kOfxImageEffectSimpleSourceClipName},
                          "no Source image at frame " + std::to_string(static_cast<int>(at)) +
                              ", which source position " + mien::format_source_position(s) + " interpolates");
    const int frame_height = host_frame(source_, before, std::floor(s), args.render_scale).height;
    const mien::ImageView out = to_core_view(output.view(), frame_height);
    const mien::ConstImageView from = to_core_view(before.view(), frame_height),
                               to = to_core_view(after.view(), frame_height);
    const mien::Rect roi = mien::intersect(to_core_rect(args.window, frame_height), out.bounds);
    // One plan (the two DIS flows) per frame, whatever the number of tiles: the inputs' unique
    // identifiers name their content; without them the plan is not kept.
    const std::string ids[] = {before.unique_id(), after.unique_id()};
    const auto plan_now = [&] { return mien::plan_frame_interpolation(from, to); };
    const auto plan = !ids[0].empty() && !ids[1].empty()
                          ? plans_.get(std::to_string(s) + "|" + std::to_string(args.render_scale.x) + "|" +
                                           std::to_string(args.render_scale.y) + "|" + ids[0] + "|" + ids[1],
                                       plan_now)
                          : std::make_shared<const mien::FrameInterpolationPlan>(plan_now());
    mien::render_interpolated_frame(from, to, s - std::floor(s), *plan, out, roi);
  }


 private:
  // map(t) from the retime sidecar, checked fresh against its fit; t outside it.
  double source_time(double time) {
    const std::string retime_path = retime_file_.value(time), fit_path = fit_file_.value(time);
    if (retime_path.empty() || !std::filesystem::exists(retime_path))
      throw mien::Error({retime_path, {}, param::retime_file},
                        "no retime file yet: set the fit file and the retime file, then press Retime");
    const auto retime = retimes_.get(retime_path);
    const auto fit = fits_.get(fit_path);
    mien::require_usable_retime(*retime, retime_path, *fit, fit_path, *mien::shared_face_model(model_path_at(time)));
    const int number = frame_offset_.sidecar_frame(time);
    const mien::RetimeFrame* frame = mien::find_retime_frame(*retime, number);
    if (!frame) {
      if (!retime->frames.empty())
        warn_frame_not_in_sidecar(handle(), source_, time, number, retime->frames.front().frame,
                                  retime->frames.back().frame, "the retime file " + retime_path);
      return time;
    }
    return frame_offset_.host_time(frame->source_position, time);
  }

  std::string model_path_at(double time) const {
    const std::string name = model_file_.value(time);
    return mien::resolve_model_path(name.empty() ? "default" : name);
  }

  // Only the chosen method's options can be set; the other's are disabled.
  void enable_method_params(double time) const {
    const bool smooth =
        static_cast<mien::RetimeMethod>(method_.value(time)) == mien::RetimeMethod::smooth;
    for (const auto& d : mien::retime_option_table()) {
      if (mien::read_by_smooth_retime_only(d))
        DoubleParam(handle(), d.param_name()).set_enabled(smooth);
      if (mien::read_by_paper_retime_only(d))
        DoubleParam(handle(), d.param_name()).set_enabled(!smooth);
    }
  }

  mien::EditSpec edit_at(double time) const {
    const auto source = static_cast<EditSource>(edit_.value(time));
    if (source == EditSource::file) return mien::read_edit_spec(edit_file_.value(time));
    mien::ExpressionEdit edit;
    edit.alpha = alpha_.value(time);
    if (!whole_shot_.value(time) || source == EditSource::replace) {
      edit.first_frame = first_frame_.value(time);
      edit.last_frame = last_frame_.value(time);
      if (*edit.last_frame < *edit.first_frame)
        throw mien::Error({{}, {}, param::last_frame}, "the edit's last frame comes before its first");
    }
    if (source == EditSource::magnitude) {
      const auto neutral = static_cast<NeutralChoice>(neutral_.value(time));
      edit.model_neutral = neutral == NeutralChoice::model;
      if (neutral == NeutralChoice::frame) edit.neutral_frame = neutral_frame_.value(time);
      if (const std::string names = components_.value(time); !names.empty())
        edit.components = mien::parse_expression_names(names, param::components);
    } else if (source == EditSource::replace) {
      edit.kind = mien::ExpressionEdit::Kind::replace;
      if (const int key = key_frame_.value(time); key != kNoKeyFrame) edit.key_frame = key;
    } else {
      edit.kind = mien::ExpressionEdit::Kind::identity;
      edit.training_identity = training_identity_.value(time);
    }
    mien::EditSpec spec;
    spec.ease_frames = ease_.value(time);
    spec.edits = {edit};
    return spec;
  }

  // The limits in seconds, converted with the fit's frame rate or, when the fit states none,
  // the Source clip's as the host gives it (mien retime assumes 25 fps there instead).
  mien::RetimeOptions options_at(double time, const std::string& fit_path) {
    mien::RetimeOptions options = retime_options_.value(time);
    if (!fits_.get(fit_path)->frame_rate)
      if (const double host = source_.frame_rate(); mien::is_valid_frame_rate(host))
        options.frame_rate = host;
    return options;
  }

 public:
  static constexpr int kNoKeyFrame = -2'000'000'000;  // replace: interpolate the section's ends

 private:
  Clip source_, output_;
  StringParam fit_file_, retime_file_, model_file_, edit_file_, components_;
  ChoiceParam edit_, method_, neutral_;
  DoubleParam alpha_;
  OptionParams<mien::RetimeOptions> retime_options_;
  BoolParam whole_shot_;
  IntParam first_frame_, last_frame_, neutral_frame_, key_frame_, training_identity_, ease_, revision_;
  FrameOffsetParam frame_offset_;
  SidecarCache<mien::FitSidecar> fits_{[](const std::string& path) { return mien::read_fit_sidecar(path); }};
  SidecarCache<mien::RetimeSidecar> retimes_{[](const std::string& path) { return mien::read_retime_sidecar(path); }};
  mien::FrameCache<mien::FrameInterpolationPlan> plans_{
      4};  // a few frames: tiles of frames rendered at once
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName).set_int(kOfxImageEffectPropTemporalClipAccess, 1);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  constexpr int kFrameLimit = 2'000'000'000;
  define_sidecar_param(params, param::fit_file, "Fit file", "the fit of the shot (Fit Face, mien fit)");
  params.define_string(param::retime_file, "Retime file", "", kOfxParamStringIsFilePath, "where the retime is written (JSON)")
      .set_int(kOfxParamPropStringFilePathExists, 0);
  params.define_string(param::model_file, "Model file", "", kOfxParamStringIsFilePath,
                       "the model the fit was made with; empty: the cache's default model");
  params.define_choice(param::edit, "Edit", kEditOptions, 0, "what to change (§5), or an edit file (docs/formats.md)");
  params.define_string(param::edit_file, "Edit file", "", kOfxParamStringIsFilePath, "an edit file (mien.edit JSON)");
  params.define_double(param::alpha, "α", 0.5, -1000, 1000,
                       "magnitude: < 1 suppresses, > 1 exaggerates; identity: how far toward the training identity");
  params.define_bool(param::whole_shot, "Whole shot", true, "edit every frame (magnitude, identity); off: the range below");
  params.define_int(param::first_frame, "First frame", 1, -kFrameLimit, kFrameLimit, "the edited section's first frame");
  params.define_int(param::last_frame, "Last frame", 1, -kFrameLimit, kFrameLimit, "the edited section's last frame");
  params.define_choice(param::neutral, "Scale about", kNeutralOptions, 0,
                       "magnitude: the face α scales about; automatic: the tracked frame nearest the model's "
                       "neutral, or with components the frame where they are weakest");
  params.define_int(param::neutral_frame, "Neutral frame", 1, -kFrameLimit, kFrameLimit, "the frame to scale about");
  params.define_string(param::components, "Expressions", "", kOfxParamStringIsSingleLine,
                       "magnitude: only these named expressions, a+b (e.g. mouthSmile_L+mouthSmile_R); empty: all");
  params.define_int(param::key_frame, "Key frame", RetimeDtw::kNoKeyFrame, -kFrameLimit, kFrameLimit,
                    "replace: the frame whose expression the section passes through; the minimum: none");
  params.define_int(param::training_identity, "Training identity", 0, 0, 100000, "identity: the model's training identity");
  params.define_int(param::ease, "Ease (frames)", 4, 0, 100000, "frames over which a section's edit eases in and out");
  define_option_params(params, mien::retime_option_table());
  define_frame_offset_param(params);
  define_analyse_button(params, kRetimeButton, "Retime", "write the retime file now");
  params.define_int(param::revision, "Revision", 0, 0, 1 << 30, "how many times the retime was written")
      .set_int(kOfxParamPropEnabled, 0);
}

}  // namespace

PluginDefinition mien::ofx::retime_dtw_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Retime DTW";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // the sidecar caches are locked
  p.supports_tiles = true;
  p.multi_resolution = true;
  p.temporal_access = true;  // frame t reads Source at map(t)
  p.frame_varying = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<RetimeDtw>(handle); };
  return p;
}
