// org.mien.BoundaryBlend: the edited frame (§4), the node form of `mien blend`. Inputs:
// Source (frame t), Retimed (the source frame j = map(t), as Retime DTW gives it) and Flow
// (Expression Flow's image of frame t). The face from Retimed, warped by the flow, over
// Source's own surroundings warped to meet it by an MLS correction; beyond the correction's
// reach the output is Source unchanged. Frames the edit leaves alone are identities, so
// hosts skip them.
#include "nodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "mien/base/error.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/host_frame.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/stage/blend_stage.hpp"
#include "mien/stage/fit_stage.hpp"
#include "mien/stage/retime_stage.hpp"

namespace {

using namespace mien::ofx;

// The parameters' names, as hosts, graphs and project files know them: each spelled once.
namespace param {
constexpr const char* fit_file = "fit_file";
constexpr const char* retime_file = "retime_file";
}  // namespace param

constexpr const char* kIdentifier = "org.mien.BoundaryBlend";
constexpr const char* kRetimed = "Retimed";
constexpr const char* kFlow = "Flow";
constexpr const char* kDescription =
    "Boundary Blend: composites the retimed face, warped by Expression Flow's image, into the "
    "Source frame (Yang et al. 2012, §4). Around the face, Source's own pixels are warped by a "
    "Moving Least Squares correction so both sides of the face's outline move the same way "
    "(this also carries a jaw that drops or rises into the neck); beyond its reach Source passes "
    "through unchanged. Needs the fit and retime sidecars to know the source frame of each frame "
    "and which frames the edit leaves alone.";

class BoundaryBlend : public Effect {
 public:
  explicit BoundaryBlend(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        retimed_(handle, kRetimed),
        flow_(handle, kFlow),
        output_(handle, kOfxImageEffectOutputClipName),
        fit_file_(handle, param::fit_file),
        retime_file_(handle, param::retime_file),
        options_(handle, mien::boundary_blend_option_table()),
        frame_offset_(handle) {}

  std::optional<Identity> is_identity(const RenderArguments& args) override {
    if (!mien::edit_leaves_frame_alone(*fits_.get(fit_file_.value(args.time)),
                                       *retimes_.get(retime_file_.value(args.time)),
                                       frame_offset_.sidecar_frame(args.time)))
      return std::nullopt;
    return Identity{kOfxImageEffectSimpleSourceClipName, args.time};
  }

  // The blend plans over the whole face whatever the window: every input's whole frame.
  void regions_of_interest(double time, const OfxRectD&, RegionsOfInterest& rois) override {
    for (const Clip* clip : {&source_, &retimed_, &flow_}) rois.set(clip->name(), clip->region_of_definition(time));
  }

  void render(const RenderArguments& args) override {
    const std::string fit_path = fit_file_.value(args.time), retime_path = retime_file_.value(args.time);
    const auto fit = fits_.get(fit_path);
    const auto retime = retimes_.get(retime_path);
    // Every render: a sidecar goes stale when its input changes, which its own cache cannot see.
    mien::require_fresh_fit(*fit, fit_path);
    mien::check_retime_made_from(*retime, retime_path, fit_path);
    const int frame = frame_offset_.sidecar_frame(args.time);
    const Image output = output_.fetch(args.time), source = source_.fetch(args.time);
    if (!output) throw mien::Error({}, "the host gave no output image");
    if (!source) throw mien::Error({{}, frame, kOfxImageEffectSimpleSourceClipName}, "no Source image");
    const int frame_height = host_frame(source_, source, args.time, args.render_scale).height;
    const mien::ImageView out = to_core_view(output.view(), frame_height);
    const mien::Rect roi = mien::intersect(to_core_rect(args.window, frame_height), out.bounds);
    const mien::RetimeFrame* retimed_frame = mien::find_retime_frame(*retime, frame);
    if (!retimed_frame && !retime->frames.empty())
      warn_frame_not_in_sidecar(handle(), source_, args.time, frame, retime->frames.front().frame,
                                retime->frames.back().frame, "the retime file " + retime_path);
    if (!retimed_frame || mien::edit_leaves_frame_alone(*fit, *retime, frame)) {
      mien::copy_pixels(to_core_view(source.view(), frame_height), out, roi);  // outside the edit
      return;
    }
    const Image retimed = retimed_.fetch(args.time), flow = flow_.fetch(args.time);
    if (!retimed) throw mien::Error({{}, frame, kRetimed}, "no Retimed image (connect Retime DTW's output)");
    if (!flow) throw mien::Error({{}, frame, kFlow}, "no Flow image (connect Expression Flow's output)");
    mien::BlendStageFrame blend;
    blend.target = to_core_view(source.view(), frame_height);
    blend.source = to_core_view(retimed.view(), frame_height);
    blend.same_frame = retimed_frame->source_position == frame;
    blend.face_flow = to_core_view(flow.view(), frame_height);
    blend.warped_channels =
        std::min(4, blend.target.channels);  // RGBA, or RGB: the host's components
    // One plan (background flow, MLS correction) per frame, whatever the number of tiles. The
    // inputs' unique identifiers name their pixels, the sidecars' addresses what they were
    // made from (kept alive with the plan); without identifiers the plan is not kept.
    const std::string ids[] = {source.unique_id(), retimed.unique_id(), flow.unique_id()};
    mien::BlendPlanKey key;
    if (!ids[0].empty() && !ids[1].empty() && !ids[2].empty()) {
      char text[120];
      std::snprintf(text, sizeof text, "%.17g|%.17g|%.17g|%p|%p|", args.time, args.render_scale.x,
                    args.render_scale.y, static_cast<const void*>(fit.get()),
                    static_cast<const void*>(retime.get()));
      key.inputs = text + ids[0] + "|" + ids[1] + "|" + ids[2];
      key.owner = std::make_shared<const Sidecars>(Sidecars{fit, retime});
    }
    stage_.render(blend, options_.value(args.time), out, roi, key);
  }

 private:
  // The sidecars a kept plan was made from.
  struct Sidecars {
    std::shared_ptr<const mien::FitSidecar> fit;
    std::shared_ptr<const mien::RetimeSidecar> retime;
  };

  Clip source_, retimed_, flow_, output_;
  StringParam fit_file_, retime_file_;
  OptionParams<mien::BoundaryBlendOptions> options_;  // boundary_blend_option_table()
  FrameOffsetParam frame_offset_;
  SidecarCache<mien::FitSidecar> fits_{[](const std::string& path) { return mien::read_fit_sidecar(path); }};
  SidecarCache<mien::RetimeSidecar> retimes_{[](const std::string& path) { return mien::read_retime_sidecar(path); }};
  mien::BoundaryBlendStage stage_{4};  // a few frames' plans: tiles of frames rendered at once
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kRetimed);
  define_clip(descriptor, kFlow);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  define_sidecar_param(params, param::fit_file, "Fit file", "the fit sidecar of the shot (mien fit, Fit Face)");
  define_sidecar_param(params, param::retime_file, "Retime file", "the retime sidecar of the edit (mien retime, Retime DTW)");
  define_option_params(params, mien::boundary_blend_option_table());
  define_frame_offset_param(params);
}

}  // namespace

PluginDefinition mien::ofx::boundary_blend_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Boundary Blend";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // sidecar caches are locked
  p.supports_tiles = true;  // inputs are asked whole, so a tile's pixels are the frame's
  p.multi_resolution = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<BoundaryBlend>(handle); };
  return p;
}
