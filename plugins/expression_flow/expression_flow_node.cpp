// org.mien.ExpressionFlow: the face flow of a retimed edit (§4, Eq. 24) as an image, the
// node form of `mien flow`. Output per pixel: R, G = backward displacement in pixels of the
// image at its render scale (output pixel p samples the retimed source frame at p + (R, G),
// y down from the top as in the flow EXR of docs/formats.md), B = 0, A = face matte. A
// compositor can drive their own STMap / IDistort with it; Boundary Blend reads it.
#include "nodes.hpp"

#include <memory>

#include "mien/base/error.hpp"
#include "mien/ofx/clip.hpp"
#include "mien/ofx/core_view.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/flow_stage_cache.hpp"
#include "mien/ofx/host_frame.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/ofx/params.hpp"
#include "mien/ofx/sequence_snapshot.hpp"
#include "mien/ofx/sidecar_frames.hpp"
#include "mien/ofx/threading.hpp"
#include "mien/pixels/expression_flow.hpp"

namespace {

using namespace mien::ofx;

// The parameters' names, as hosts, graphs and project files know them: each spelled once.
namespace param {
constexpr const char* fit_file = "fit_file";
constexpr const char* retime_file = "retime_file";
}  // namespace param

constexpr const char* kIdentifier = "org.mien.ExpressionFlow";
constexpr const char* kDescription =
    "Expression Flow: the backward map that moves the face of the retimed source frame j to the "
    "edit's target expression at frame t's pose (Eq. 24 of Yang et al. 2012), rasterised from the "
    "fitted face mesh. R, G: displacement in pixels (y down), A: the face matte. Needs the fit "
    "sidecar (Fit Face) and the retime sidecar (Retime DTW) of the same shot; frames the retime "
    "does not cover have no flow.";

class ExpressionFlow : public Effect {
 public:
  explicit ExpressionFlow(OfxImageEffectHandle handle)
      : Effect(handle),
        source_(handle, kOfxImageEffectSimpleSourceClipName),
        output_(handle, kOfxImageEffectOutputClipName),
        fit_file_(handle, param::fit_file),
        retime_file_(handle, param::retime_file),
        model_file_(handle, kModelFileParam),
        options_(handle, mien::expression_flow_option_table()),
        frame_offset_(handle) {}

  void render(const RenderArguments& args) override {
    const Image output = output_.fetch(args.time);
    if (!output) throw mien::Error({}, "the host gave no output image");
    const PixelView& out = output.view();
    if (out.components != 4) throw mien::Error({}, "the flow is an RGBA image");
    const std::shared_ptr<const mien::ExpressionFlowStage> stage = shared_flow_stage(
        model_file_.value(args.time), fit_file_.value(args.time), retime_file_.value(args.time));
    snapshot_.check(fit_file_.value(args.time));
    snapshot_.check(retime_file_.value(args.time));
    // The fit's full-resolution frame on the host's, at its render scale.
    const HostFrame frame = host_frame(source_, output, args.time, args.render_scale);
    const double to_frame = sidecar_to_frame_scale(
        frame, stage->fit().image_width, stage->fit().image_height, fit_file_.value(args.time));
    const mien::ImageView view = to_core_view(out, frame.height);
    const mien::Rect roi = mien::intersect(to_core_rect(args.window, frame.height), view.bounds);
    stage->render(frame_offset_.sidecar_frame(args.time), options_.value(args.time), view, roi,
                  frame.render_scale.x * to_frame, frame.render_scale.y * to_frame,
                  mien::FlowStart::retimed_source, host_row_bands());
  }

  void begin_sequence(double, double) override { snapshot_.begin(); }
  void end_sequence(double, double) override { snapshot_.end(); }

 private:
  Clip source_;
  Clip output_;
  SequenceSnapshot snapshot_;
  StringParam fit_file_;
  StringParam retime_file_;
  StringParam model_file_;
  OptionParams<mien::ExpressionFlowOptions> options_;  // expression_flow_option_table()
  FrameOffsetParam frame_offset_;
};

void describe_in_context(OfxImageEffectHandle descriptor, const std::string&) {
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  const ParamDefiner params(descriptor);
  define_sidecar_param(params, param::fit_file, "Fit file", "the fit sidecar of the shot (mien fit, Fit Face)");
  define_sidecar_param(params, param::retime_file, "Retime file", "the retime sidecar of the edit (mien retime, Retime DTW)");
  define_flow_params(params);
  define_frame_offset_param(params);
}

}  // namespace

PluginDefinition mien::ofx::expression_flow_definition() {
  PluginDefinition p;
  p.identifier = kIdentifier;
  p.label = "Expression Flow";
  p.description = kDescription;
  p.contexts = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};
  p.thread_safety = kOfxImageEffectRenderFullySafe;  // the stage cache is locked
  p.supports_tiles = true;
  p.multi_resolution = true;
  p.describe_in_context = describe_in_context;
  p.create = [](OfxImageEffectHandle handle) { return std::make_unique<ExpressionFlow>(handle); };
  return p;
}
