// The expression flow stage as `mien flow` and the Expression Flow node run it: a retimed
// edit (the model, the fit and retime sidecars, checked together once) and, for any output
// frame, its flow image (§4, Eq. 24): R, G the backward displacement in pixels, B 0, A the
// face matte. Neither front end builds the edit's frames, the mesh topology or the mesh.
#pragma once

#include <memory>
#include <string>

#include "mien/base/frame_cache.hpp"
#include "mien/base/row_bands.hpp"
#include "mien/image/image_view.hpp"
#include "mien/model/face_model.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien {

class ExpressionFlowStage {
 public:
  // Refuses a retime not made from the fit at `fit_path` as it is now, a fit made with
  // another model or stale against its landmarks (require_usable_retime), and sidecars that do
  // not belong together (EditFrames); errors name the file and the frame. Shares ownership of
  // the three, so a caller may cache the stage alone.
  ExpressionFlowStage(std::shared_ptr<const FaceModel> model, std::shared_ptr<const FitSidecar> fit,
                      const std::string& fit_path, std::shared_ptr<const RetimeSidecar> retime,
                      const std::string& retime_path);

  // The edit's output frames, their source positions and which it leaves alone.
  const EditFrames& frames() const { return *frames_; }
  const FaceModel& model() const { return *model_; }
  const FitSidecar& fit() const { return *fit_; }
  const RetimeSidecar& retime() const { return *retime_; }
  // Whether this stage was built from these three (a node's cache key: the sidecar caches give
  // a new object when a file's content changes).
  bool made_from(const std::shared_ptr<const FaceModel>& model,
                 const std::shared_ptr<const FitSidecar>& fit,
                 const std::shared_ptr<const RetimeSidecar>& retime) const {
    return model == model_ && fit == fit_ && retime == retime_;
  }

  // Frame t's flow over `roi` of `out` (4 float channels), the face drawn at `scale_x`,
  // `scale_y` times the fit's pixels (a host's render scale; 1 for the frame itself), starting
  // from the face of s(t) or of frame t itself (`start`). A frame the retime does not hold
  // has no flow: zeros over `roi`. The frame's mesh is made once and kept for the frame's
  // other tiles (the last few frames, any options), so a tile costs little beyond its pixels.
  // The rows are drawn in `bands` (one band when empty), after the mesh is made.
  void render(int t, const ExpressionFlowOptions& options, const ImageView& out, const Rect& roi,
              double scale_x = 1, double scale_y = 1, FlowStart start = FlowStart::retimed_source,
              const RowBands& bands = {}) const;

  // How many frame meshes were made, to be kept for the frame's tiles (for tests).
  int meshes_computed() const { return meshes_.computed(); }

 private:
  std::shared_ptr<const FaceModel> model_;
  std::shared_ptr<const FitSidecar> fit_;
  std::shared_ptr<const RetimeSidecar> retime_;
  std::unique_ptr<EditFrames> frames_;
  std::unique_ptr<FlowTopology> topology_;
  // A frame's mesh at one render scale with its triangles binned, for all its tiles.
  struct DrawnMesh {
    FlowMesh mesh;
    TriangleBins bins;
  };
  // The stage is shared by every node instance of the same files (shared_flow_stage): a few
  // frames at once, each perhaps at two scales (a host's viewer and its render) and from both
  // starts (Expression Flow's, and Boundary Blend drawing its own). About 1 MB each.
  mutable FrameCache<DrawnMesh> meshes_{8};
};

}  // namespace mien
