// org.mien.BoundaryBlend: the edited frame (§4), the node form of `mien blend`. Inputs:
// Source (frame t), Retimed (the source frame j = map(t), as Retime DTW gives it) and Flow
// (Expression Flow's image of frame t). The face from Retimed, warped by the flow, over
// Source's own surroundings warped to meet it by an MLS correction; beyond the correction's
// reach the output is Source unchanged. Frames the edit leaves alone are identities, so
// hosts skip them.
//
// Retimed and Flow are optional, and the filter context has neither: a host that gives a
// node one clip at one time (melt and the editors built on it) can still run an edit. Without
// Flow the node draws the flow inside (as Expression Flow would); without Retimed the face
// comes from Source at t, and the flow alone moves it to the target (FlowStart::frame_itself):
// the whole edit where the retime is the identity (band 0), and at every frame the smooth
// retime keeps in place; a frame the retime draws from elsewhere is rendered from t too, with
// a warning that says so.
#include "nodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/base/frame_cache.hpp"
#include "mien/base/option_table.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/flow_stage_cache.hpp"
#include "mien/ofx/host_frame.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/sequence_snapshot.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/ofx/threading.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/stage/blend_stage.hpp"
#include "mien/stage/fit_stage.hpp"
#include "mien/stage/flow_stage.hpp"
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
    "and which frames the edit leaves alone. Without a Flow input the node draws the flow itself "
    "(Model file and Max residual as in Expression Flow); without a Retimed input (and in hosts "
    "that offer only the filter context) the face comes from Source at the same frame and the "
    "flow alone moves it: the whole edit for a retime with a DTW band of 0, and every frame the "
    "smooth retime keeps in place.";

class BoundaryBlend : public Effect {
 public:
  explicit BoundaryBlend(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        fit_file_(handle, param::fit_file),
        retime_file_(handle, param::retime_file),
        model_file_(handle, kModelFileParam),
        options_(handle, mien::boundary_blend_option_table()),
        flow_options_(handle, mien::expression_flow_option_table()),
        frame_offset_(handle) {
    if (context() == kOfxImageEffectContextGeneral) {  // the filter context defines neither
      retimed_.emplace(handle, kRetimed);
      flow_.emplace(handle, kFlow);
    }
  }

  std::optional<Identity> is_identity(const RenderArguments& args) override {
    const std::string fit_path = fit_file_.value(args.time),
                      retime_path = retime_file_.value(args.time);
    const auto fit = fits_.get(fit_path);
    const auto retime = retimes_.get(retime_path);
    snapshot_.check(fit_path);
    snapshot_.check(retime_path);
    if (!mien::edit_leaves_frame_alone(*fit, *retime, frame_offset_.sidecar_frame(args.time),
                                       flow_start()))
      return std::nullopt;
    return Identity{kOfxImageEffectSimpleSourceClipName, args.time};
  }

  // The blend plans over the whole face whatever the window: every input's whole frame.
  void regions_of_interest(double time, const OfxRectD&, RegionsOfInterest& rois) override {
    rois.set(source_.name(), source_.region_of_definition(time));
    for (const std::optional<Clip>* clip : {&retimed_, &flow_})
      if (*clip && (*clip)->connected())
        rois.set((*clip)->name(), (*clip)->region_of_definition(time));
  }

  void render(const RenderArguments& args) override {
    const std::string fit_path = fit_file_.value(args.time), retime_path = retime_file_.value(args.time);
    const auto fit = fits_.get(fit_path);
    const auto retime = retimes_.get(retime_path);
    snapshot_.check(fit_path);
    snapshot_.check(retime_path);
    // Every render: a sidecar goes stale when its input changes, which its own cache cannot see.
    mien::require_fresh_fit(*fit, fit_path);
    mien::check_retime_made_from(*retime, retime_path, fit_path);
    const int frame = frame_offset_.sidecar_frame(args.time);
    const Image output = output_.fetch(args.time), source = source_.fetch(args.time);
    if (!output) throw mien::Error({}, "the host gave no output image");
    if (!source) throw mien::Error({{}, frame, kOfxImageEffectSimpleSourceClipName}, "no Source image");
    const HostFrame host = host_frame(source_, source, args.time, args.render_scale);
    const mien::ImageView out = to_core_view(output.view(), host.height);
    const mien::Rect roi = mien::intersect(to_core_rect(args.window, host.height), out.bounds);
    const mien::RetimeFrame* retimed_frame = mien::find_retime_frame(*retime, frame);
    if (!retimed_frame && !retime->frames.empty())
      warn_frame_not_in_sidecar(handle(), source_, args.time, frame, retime->frames.front().frame,
                                retime->frames.back().frame, "the retime file " + retime_path);
    const mien::FlowStart start = flow_start();
    if (!retimed_frame || mien::edit_leaves_frame_alone(*fit, *retime, frame, start)) {
      mien::copy_pixels(to_core_view(source.view(), host.height), out, roi);  // outside the edit
      return;
    }
    const bool drawn_elsewhere = retimed_frame->source_position != frame;
    if (start == mien::FlowStart::frame_itself && drawn_elsewhere)
      warn_rendered_in_place(frame, retimed_frame->source_position, retime_path);

    mien::BlendStageFrame blend;
    blend.target = to_core_view(source.view(), host.height);
    blend.same_frame = start == mien::FlowStart::frame_itself || !drawn_elsewhere;
    Image retimed;
    if (!blend.same_frame) {
      retimed = retimed_->fetch(args.time);
      // Connected (flow_start() says so), so the host had no image there: the source frame
      // the retime draws from is what is missing, more likely than the connection.
      if (!retimed)
        throw mien::Error({{}, frame, kRetimed},
                          "the Retimed input gave no image for frame " + std::to_string(frame) +
                              " (its source position " +
                              mien::format_option_number(retimed_frame->source_position) +
                              "): is that source frame missing from the plate?");
      blend.source = to_core_view(retimed.view(), host.height);
    } else {
      blend.source = blend.target;  // not read: s(t) = t
    }
    blend.warped_channels =
        std::min(4, blend.target.channels);  // RGBA, or RGB: the host's components

    // The flow: the Flow input's, or drawn here over Source's pixels at the render scale.
    Image flow;
    std::shared_ptr<const DrawnFlow> drawn;
    std::string flow_id;
    if (flow_ && flow_->connected()) {
      if (start == mien::FlowStart::frame_itself && drawn_elsewhere)
        throw mien::Error({retime_path, frame, kFlow},
                          "the Flow input moves the face of source position " +
                              mien::format_option_number(retimed_frame->source_position) +
                              ", but Retimed is not connected, so the face is frame " +
                              std::to_string(frame) +
                              "'s: connect Retimed, or disconnect Flow to let the node draw it");
      flow = flow_->fetch(args.time);
      if (!flow)
        throw mien::Error({{}, frame, kFlow}, "no Flow image (connect Expression Flow's output)");
      blend.face_flow = to_core_view(flow.view(), host.height);
      flow_id = flow.unique_id();
    } else {
      drawn = draw_flow(args, host, frame, start, blend.target.bounds);
      blend.face_flow = drawn->view();
      flow_id = drawn->key;
    }

    // One plan (background flow, MLS correction) per frame, whatever the number of tiles. The
    // inputs' unique identifiers name their pixels, the sidecars' addresses what they were
    // made from (kept alive with the plan); without identifiers the plan is not kept.
    const std::string ids[] = {source.unique_id(), blend.same_frame ? "-" : retimed.unique_id(),
                               flow_id};
    mien::BlendPlanKey key;
    if (!ids[0].empty() && !ids[1].empty() && !ids[2].empty()) {
      char text[120];
      std::snprintf(text, sizeof text, "%.17g|%.17g|%.17g|%p|%p|", args.time, args.render_scale.x,
                    args.render_scale.y, static_cast<const void*>(fit.get()),
                    static_cast<const void*>(retime.get()));
      key.inputs = text + ids[0] + "|" + ids[1] + "|" + ids[2];
      key.owner = std::make_shared<const PlanInputs>(PlanInputs{fit, retime, drawn});
    }
    stage_.render(blend, options_.value(args.time), out, roi, key, host_row_bands());
  }

 private:
  // A flow the node drew itself, over the whole frame (the plan reads all of it) and kept for
  // the frame's other tiles; `key` names everything it was drawn from.
  struct DrawnFlow {
    std::string key;
    std::shared_ptr<const mien::ExpressionFlowStage> stage;  // what `key`'s address names
    mien::Rect bounds;
    std::vector<float> pixels;  // RGBA, rows top-down
    mien::ConstImageView view() const {
      return {pixels.data(), bounds, static_cast<std::ptrdiff_t>(bounds.width) * 4 * 4, 4};
    }
  };

  // The sidecars and drawn flow a kept plan was made from.
  struct PlanInputs {
    std::shared_ptr<const mien::FitSidecar> fit;
    std::shared_ptr<const mien::RetimeSidecar> retime;
    std::shared_ptr<const DrawnFlow> flow;
  };

  // The face comes from Retimed (the image at s(t)) when it is connected, else from Source at t.
  mien::FlowStart flow_start() const {
    return retimed_ && retimed_->connected() ? mien::FlowStart::retimed_source
                                             : mien::FlowStart::frame_itself;
  }

  std::shared_ptr<const DrawnFlow> draw_flow(const RenderArguments& args, const HostFrame& host,
                                             int frame, mien::FlowStart start,
                                             const mien::Rect& bounds) {
    const std::string fit_path = fit_file_.value(args.time);
    auto stage =
        shared_flow_stage(model_file_.value(args.time), fit_path, retime_file_.value(args.time));
    const double to_frame =
        sidecar_to_frame_scale(host, stage->fit().image_width, stage->fit().image_height, fit_path);
    const mien::ExpressionFlowOptions options = flow_options_.value(args.time);
    char text[160];
    std::snprintf(text, sizeof text, "drawn|%d|%d|%.17g|%.17g|%p|%d %d %d %d|", frame,
                  static_cast<int>(start), args.render_scale.x * to_frame,
                  args.render_scale.y * to_frame, static_cast<const void*>(stage.get()), bounds.x,
                  bounds.y, bounds.width, bounds.height);
    const std::string key = text + mien::options_key(mien::expression_flow_option_table(), options);
    return drawn_flows_.get(key, [&] {
      DrawnFlow drawn{key, stage, bounds,
                      std::vector<float>(static_cast<size_t>(bounds.width) * bounds.height * 4)};
      const mien::ImageView view{drawn.pixels.data(), bounds,
                                 static_cast<std::ptrdiff_t>(bounds.width) * 4 * 4, 4};
      stage->render(frame, options, view, bounds, args.render_scale.x * to_frame,
                    args.render_scale.y * to_frame, start, host_row_bands());
      return drawn;
    });
  }

  void warn_rendered_in_place(int frame, double source_position, const std::string& retime_path) {
    set_persistent_message(
        handle(), kOfxMessageWarning,
        "Frame " + std::to_string(frame) + ": " + retime_path + " draws it from source position " +
            mien::format_option_number(source_position) +
            ", an image this node has no input for (Retimed is not connected, or the host offers "
            "the filter context only). It is rendered from frame " +
            std::to_string(frame) +
            " itself, the flow alone moving its face, so the expression may fall short of the "
            "target. For such a host, retime with a DTW band of 0 s (the identity map).");
  }

  void begin_sequence(double, double) override { snapshot_.begin(); }
  void end_sequence(double, double) override { snapshot_.end(); }

  Clip source_, output_;
  std::optional<Clip> retimed_, flow_;  // the general context's
  SequenceSnapshot snapshot_;
  StringParam fit_file_, retime_file_, model_file_;
  OptionParams<mien::BoundaryBlendOptions> options_;        // boundary_blend_option_table()
  OptionParams<mien::ExpressionFlowOptions> flow_options_;  // expression_flow_option_table()
  FrameOffsetParam frame_offset_;
  SidecarCache<mien::FitSidecar> fits_{[](const std::string& path) { return mien::read_fit_sidecar(path); }};
  SidecarCache<mien::RetimeSidecar> retimes_{
      [](const std::string& path) { return mien::read_retime_sidecar(path); }};
  mien::FrameCache<DrawnFlow> drawn_flows_{2};  // the frames being rendered in tiles
  mien::BoundaryBlendStage stage_{4};  // a few frames' plans: tiles of frames rendered at once
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string& context) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  if (context == kOfxImageEffectContextGeneral) {
    define_clip(descriptor, kRetimed, /*optional=*/true);
    define_clip(descriptor, kFlow, /*optional=*/true);
  }
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  define_sidecar_param(params, param::fit_file, "Fit file", "the fit sidecar of the shot (mien fit, Fit Face)");
  define_sidecar_param(params, param::retime_file, "Retime file", "the retime sidecar of the edit (mien retime, Retime DTW)");
  define_option_params(params, mien::boundary_blend_option_table());
  define_flow_params(params);
  define_frame_offset_param(params);
}

}  // namespace

PluginDefinition mien::ofx::boundary_blend_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Boundary Blend";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // sidecar caches are locked
  p.supports_tiles = true;  // inputs are asked whole, so a tile's pixels are the frame's
  p.multi_resolution = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<BoundaryBlend>(handle); };
  return p;
}
