// Expression Flow (§4, Eq. 24): the backward map that moves the face of source frame j
// (expression β_j, pose R_j, identity γ) to the target expression β'_t at frame t's pose R_t
// (identity γ'), rasterised from the mesh.
//
// The target mesh is drawn in frame t with a z-buffer; at each pixel it covers, the same
// barycentric combination of the source mesh's projected vertices is where that pixel
// samples I_j. So the map needs no inversion, and at vertex k it is exactly
//     source_k − target_k = −F_k^(face)          (Eq. 24, as a backward displacement).
//
// Region: the model's mesh (ICT's full face area: face, jaw, cheeks to the ears, forehead;
// docs/model.md) down to 1 cm below the jaw line, because a smile or a jaw drop moves all of
// it. The neck further down is left out: it does not follow the head (on franck it runs
// into the collar, which a face flow would drag along with every nod), so the background
// flow and the boundary correction move it. The mesh's holes (eyes, mouth) are closed by
// fans from each hole's centroid, so the eye openings and the mouth interior move with the
// face instead of showing a hole in the matte.
//
// Maximal warp (§5.4): the flow splits per vertex into the pose change (frame j's face at
// pose R_t against pose R_j) and the residual expression change (β'_t against β_j, both at
// R_t). The residual's length is limited with a smooth roll-off, |r| -> |r| / (1 + (|r|/L)^4)^¼,
// so a target far beyond the most extreme expression DTW found does not stretch the source
// face unrealistically, while small residuals pass almost unchanged.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/base/option_table.hpp"
#include "mien/image/image_view.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/pose.hpp"
#include "mien/pixels/triangle_bins.hpp"

namespace mien {

struct ExpressionFlowOptions {
  // L of the roll-off, in cm on the face (so the same at any resolution): about the full
  // travel of a mouth corner in ICT's widest smile. A residual of 0.5 cm loses 0.3 %, 1 cm
  // 4.4 %, 1.5 cm 16 %; none ever exceeds L. 0: no limit. 0 to 100 (the option table).
  double max_residual_cm = 1.5;

  // Throws mien::Error naming the option outside its range (expression_flow_option_table()).
  void validate() const;
};

// The options a user sets, each described once: `mien flow`'s flags and the Expression Flow
// node's parameters come from it.
const OptionTable<ExpressionFlowOptions>& expression_flow_option_table();

// The mesh the flow is drawn from: the model's triangles plus the caps over its holes, whose
// extra vertices (one per hole) follow the model's vertices.
class FlowTopology {
 public:
  // `neck_cm`: how far below the mean face's jaw line (iBUG points 0-16, seen from the
  // front) the mesh is kept.
  explicit FlowTopology(const FaceModel& model, double neck_cm = 1.0);

  int model_vertices() const { return model_vertices_; }
  int vertex_count() const { return model_vertices_ + static_cast<int>(holes_.size()); }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }  // model's, then caps
  // Boundary loops of the model's mesh other than its outline: one per hole (eyes, mouth).
  const std::vector<std::vector<int>>& holes() const { return holes_; }
  // The vertices of `shape` (3 × model_vertices) with each hole's centroid appended.
  Eigen::Matrix3Xd with_caps(const Eigen::Matrix3Xd& shape) const;

 private:
  int model_vertices_ = 0;
  std::vector<std::vector<int>> holes_;
  Eigen::Matrix3Xi triangles_;
};

// One output frame's two faces, as the model's shapes (3 × N, cm) and weak-perspective poses.
struct FlowFaces {
  Eigen::Matrix3Xd source_shape;  // s(β_j, γ): the face as it is in frame j
  Pose source_pose;               // R_j
  Eigen::Matrix3Xd target_shape;  // s(β'_t, γ'): the face frame t should show
  Pose target_pose;               // R_t
};

// The flow mesh of one frame: per vertex (caps included) where it lies in the target frame
// (x, y in image coordinates, depth toward the camera) and where it lies in the source frame.
struct FlowMesh {
  Eigen::Matrix3Xd target;  // residual-limited
  Eigen::Matrix2Xd source;
};

FlowMesh build_flow_mesh(const FlowTopology& topology, const FlowFaces& faces,
                         const ExpressionFlowOptions& options = {});

// The same mesh in the pixels of an image `scale_x` × `scale_y` the full-resolution frame's
// size (an OFX render scale): positions, and so the displacements, scale with it.
FlowMesh scaled_flow_mesh(FlowMesh mesh, double scale_x, double scale_y);

// The pixels the target face may cover (its projected bounding box, rounded out), in image
// coordinates; empty when the face lies outside `frame`.
Rect flow_mesh_bounds(const FlowMesh& mesh, const Rect& frame);

// Writes the flow image over `roi` (inside `flow.bounds`): per pixel R, G = backward
// displacement in pixels (p samples I_j at p + (R, G)), B = 0, A = the face matte (the
// mesh's coverage, anti-aliased from 4 × 4 sub-samples). Pixels the face does not cover
// are (0, 0, 0, 0); a silhouette pixel whose centre is uncovered takes the mean
// displacement of its covered neighbours. `flow` has at least 4 channels; others are left
// as they are. Any tiling of a frame into ROIs gives the pixels of the whole frame.
// `bins`, the topology's triangles binned on `mesh.target`, makes a small ROI cheap (a
// host's tile); the pixels are the same without.
void render_expression_flow(const FlowTopology& topology, const FlowMesh& mesh,
                            const ImageView& flow, const Rect& roi,
                            const TriangleBins* bins = nullptr);

}  // namespace mien
