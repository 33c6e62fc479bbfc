#include "mien/stage/flow_stage.hpp"

#include <algorithm>

#include "mien/base/error.hpp"
#include "mien/stage/retime_stage.hpp"

namespace mien {

ExpressionFlowStage::ExpressionFlowStage(std::shared_ptr<const FaceModel> model,
                                         std::shared_ptr<const FitSidecar> fit,
                                         const std::string& fit_path,
                                         std::shared_ptr<const RetimeSidecar> retime,
                                         const std::string& retime_path)
    : model_(std::move(model)), fit_(std::move(fit)), retime_(std::move(retime)) {
  if (!model_ || !fit_ || !retime_) throw Error({}, "ExpressionFlowStage: a null input");
  require_usable_retime(*retime_, retime_path, *fit_, fit_path, *model_);
  frames_ = std::make_unique<EditFrames>(*model_, *fit_, *retime_, retime_path);
  topology_ = std::make_unique<FlowTopology>(*model_);
}

void ExpressionFlowStage::render(int t, const ExpressionFlowOptions& options, const ImageView& out,
                                 const Rect& roi, double scale_x, double scale_y, FlowStart start,
                                 const RowBands& bands) const {
  if (out.channels != 4) throw Error({}, "the flow is an RGBA image");
  if (!frames_->has_frame(t)) {  // outside the edit: no face moves
    for (int y = roi.y; y < roi.y + roi.height; ++y)
      std::fill(out.pixel(roi.x, y), out.pixel(roi.x, y) + 4 * roi.width, 0.0f);
    return;
  }
  // Everything the mesh depends on besides the sidecars this stage was made from.
  const std::string key = std::to_string(t) + "|" +
                          (start == FlowStart::frame_itself ? "itself" : "source") + "|" +
                          options_key(expression_flow_option_table(), options) + "|" +
                          format_option_number(scale_x) + "|" + format_option_number(scale_y);
  const std::shared_ptr<const DrawnMesh> drawn = meshes_.get(key, [&] {
    // Scaling by 1 leaves every coordinate as it is: the frame itself is drawn bit for bit.
    FlowMesh mesh = scaled_flow_mesh(build_flow_mesh(*topology_, frames_->faces(t, start), options),
                                     scale_x, scale_y);
    TriangleBins bins(mesh.target, topology_->triangles());
    return DrawnMesh{std::move(mesh), std::move(bins)};
  });
  run_in_row_bands(bands, roi.y, roi.y + roi.height, [&](int y0, int y1) {
    render_expression_flow(*topology_, drawn->mesh, out, Rect{roi.x, y0, roi.width, y1 - y0},
                           &drawn->bins);
  });
}

}  // namespace mien
