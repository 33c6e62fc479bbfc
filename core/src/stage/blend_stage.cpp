#include "mien/stage/blend_stage.hpp"

#include "mien/base/error.hpp"

namespace mien {
namespace {

BlendFrame blend_frame(const BlendStageFrame& frame) {
  BlendFrame blend;
  blend.target = frame.target;
  // Exactly frame t: the source is the target itself, and no background flow is computed.
  blend.source = frame.same_frame ? frame.target : frame.source;
  blend.same_frame = frame.same_frame;
  blend.face_flow = frame.face_flow;
  return blend;
}

// The options as the frame is blended: its warped channels (the caller's), checked.
BoundaryBlendOptions frame_options(const BoundaryBlendOptions& given,
                                   const BlendStageFrame& frame) {
  BoundaryBlendOptions options = given;
  options.warped_channels = frame.warped_channels;
  options.validate();
  return options;
}

}  // namespace

int blend_warped_channels(const std::vector<std::string>& c, const std::string& path, int frame) {
  if (c.size() >= 4 && c[0] == "R" && c[1] == "G" && c[2] == "B" && c[3] == "A") return 4;
  if (c.size() >= 3 && c[0] == "R" && c[1] == "G" && c[2] == "B") return 3;
  throw Error({path, frame, "channels"}, "needs R, G, B (and A) as its first channels");
}

std::shared_ptr<const BlendPlan> BoundaryBlendStage::plan(const BlendStageFrame& frame,
                                                          const BoundaryBlendOptions& given,
                                                          const BlendPlanKey& key,
                                                          const RowBands& bands) {
  const BoundaryBlendOptions options = frame_options(given, frame);
  const auto compute = [&] {
    return KeptPlan{key.owner, plan_boundary_blend(blend_frame(frame), options, bands)};
  };
  // Everything a plan depends on besides the pixels the caller names: the options (all of
  // them, from the option table, so a new option needs no change here) and s(t) = t.
  const std::shared_ptr<const KeptPlan> kept =
      key.inputs.empty() || plans_.capacity() == 0
          ? std::make_shared<const KeptPlan>(compute())
          : plans_.get(options_key(boundary_blend_option_table(), options) + "|" +
                           std::to_string(options.warped_channels) + "|" +
                           (frame.same_frame ? "same" : "moved") + "|" + key.inputs,
                       compute);
  return {kept, &kept->plan};  // shares the kept entry's ownership
}

std::shared_ptr<const BlendPlan> BoundaryBlendStage::render(const BlendStageFrame& frame,
                                                            const BoundaryBlendOptions& given,
                                                            const ImageView& out, const Rect& roi,
                                                            const BlendPlanKey& key,
                                                            const RowBands& bands) {
  const std::shared_ptr<const BlendPlan> planned = plan(frame, given, key, bands);
  const BoundaryBlendOptions options = frame_options(given, frame);
  run_in_row_bands(bands, roi.y, roi.y + roi.height, [&](int y0, int y1) {
    render_boundary_blend(blend_frame(frame), *planned, options, out,
                          Rect{roi.x, y0, roi.width, y1 - y0});
  });
  return planned;
}

double BoundaryBlendStage::seam_ratio(const BlendStageFrame& frame, const BlendPlan& plan,
                                      const ConstImageView& edited) {
  return seam_gradient_ratio(blend_frame(frame), plan, edited);
}

}  // namespace mien
