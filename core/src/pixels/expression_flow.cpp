#include "mien/pixels/expression_flow.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "mien/base/error.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/pixels/rasterizer.hpp"

namespace mien {
namespace {

// The closed boundary loops of a triangle mesh: chains of edges that only one triangle uses.
std::vector<std::vector<int>> boundary_loops(const Eigen::Matrix3Xi& triangles) {
  std::map<std::pair<int, int>, int> edge_uses;  // undirected edge -> triangles using it
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = triangles(e, t), b = triangles((e + 1) % 3, t);
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
    }
  std::multimap<int, int> next;  // boundary edges in the triangles' own direction
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = triangles(e, t), b = triangles((e + 1) % 3, t);
      if (edge_uses[{std::min(a, b), std::max(a, b)}] == 1) next.emplace(a, b);
    }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop{next.begin()->first};
    for (;;) {
      const auto step = next.find(loop.back());
      if (step == next.end()) break;  // an open chain (a non-manifold mesh): not a hole
      const int to = step->second;
      next.erase(step);
      if (to == loop.front()) break;
      loop.push_back(to);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

double loop_perimeter(const std::vector<int>& loop, const Eigen::Matrix3Xd& shape) {
  double length = 0;
  for (size_t i = 0; i < loop.size(); ++i)
    length += (shape.col(loop[i]) - shape.col(loop[(i + 1) % loop.size()])).norm();
  return length;
}

// Shortens a 2D residual smoothly: |r| / (1 + (|r|/L)^4)^(1/4), never longer than L.
Eigen::Vector2d limit_residual(const Eigen::Vector2d& residual, double limit_px) {
  if (!(limit_px > 0) || !std::isfinite(limit_px)) return residual;
  const double ratio = residual.norm() / limit_px;
  return residual / std::pow(1.0 + ratio * ratio * ratio * ratio, 0.25);
}


// The jaw line of the mean face seen from the front: the iBUG jaw landmarks 0-16, as the
// height y(x) of a polyline (held at its ends' heights beyond them).
double jaw_height_at(const Eigen::Matrix2Xd& jaw, double x) {
  if (x <= jaw(0, 0)) return jaw(1, 0);
  for (Eigen::Index i = 1; i < jaw.cols(); ++i)
    if (x <= jaw(0, i)) {
      const double t = (x - jaw(0, i - 1)) / std::max(1e-12, jaw(0, i) - jaw(0, i - 1));
      return jaw(1, i - 1) + t * (jaw(1, i) - jaw(1, i - 1));
    }
  return jaw(1, jaw.cols() - 1);
}

// The model's triangles without the neck: those with a vertex more than `neck_cm` below
// the jaw line. The neck does not follow the head (the collar, the shoulders), so it is
// left to the background flow and the boundary correction.
Eigen::Matrix3Xi triangles_above_the_neck(const FaceModel& model, const Eigen::Matrix3Xd& mean_face,
                                          double neck_cm) {
  const std::vector<int>& landmarks = model.landmarks_ibug68();
  if (landmarks.size() < static_cast<size_t>(ibug68::kJaw.size())) return model.triangles();
  Eigen::Matrix2Xd jaw(2, ibug68::kJaw.size());
  for (int k = ibug68::kJaw.first; k <= ibug68::kJaw.last; ++k)
    jaw.col(k) = mean_face.col(landmarks[static_cast<size_t>(k)]).head<2>();
  // iBUG 0 is the subject's right (x negative in the model): x grows along the jaw.
  if (jaw(0, 0) > jaw(0, 16)) jaw = jaw.rowwise().reverse().eval();
  std::vector<bool> neck(static_cast<size_t>(mean_face.cols()));
  for (Eigen::Index v = 0; v < mean_face.cols(); ++v)
    neck[static_cast<size_t>(v)] = mean_face(1, v) < jaw_height_at(jaw, mean_face(0, v)) - neck_cm;
  const Eigen::Matrix3Xi& all = model.triangles();
  Eigen::Matrix3Xi kept(3, all.cols());
  Eigen::Index count = 0;
  for (Eigen::Index t = 0; t < all.cols(); ++t)
    if (!neck[all(0, t)] && !neck[all(1, t)] && !neck[all(2, t)]) kept.col(count++) = all.col(t);
  return kept.leftCols(count);
}

}  // namespace

FlowTopology::FlowTopology(const FaceModel& model, double neck_cm) : model_vertices_(model.vertex_count()) {
  const Eigen::Matrix3Xd mean_face = model.shape(model.neutral_expression(), model.mean_identity());
  const Eigen::Matrix3Xi faces = triangles_above_the_neck(model, mean_face, neck_cm);
  std::vector<std::vector<int>> loops = boundary_loops(faces);
  if (loops.empty()) throw Error({}, "face model: the mesh has no boundary (no outline to draw)");
  // The outline is the longest loop on the mean face; every other loop is a hole.
  const auto outline = std::max_element(loops.begin(), loops.end(), [&](const auto& a, const auto& b) {
    return loop_perimeter(a, mean_face) < loop_perimeter(b, mean_face);
  });
  loops.erase(outline);
  holes_ = std::move(loops);

  Eigen::Index cap_triangles = 0;
  for (const auto& hole : holes_) cap_triangles += static_cast<Eigen::Index>(hole.size());
  triangles_.resize(3, faces.cols() + cap_triangles);
  triangles_.leftCols(faces.cols()) = faces;
  Eigen::Index t = faces.cols();
  for (size_t h = 0; h < holes_.size(); ++h) {
    const int centre = model_vertices_ + static_cast<int>(h);
    const auto& hole = holes_[h];
    for (size_t i = 0; i < hole.size(); ++i)
      triangles_.col(t++) << hole[i], hole[(i + 1) % hole.size()], centre;
  }
}

Eigen::Matrix3Xd FlowTopology::with_caps(const Eigen::Matrix3Xd& shape) const {
  if (shape.cols() != model_vertices_)
    throw Error({}, "flow: a shape of " + std::to_string(shape.cols()) +
                        " vertices for a model of " + std::to_string(model_vertices_));
  Eigen::Matrix3Xd out(3, vertex_count());
  out.leftCols(model_vertices_) = shape;
  for (size_t h = 0; h < holes_.size(); ++h) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const int v : holes_[h]) centroid += shape.col(v);
    out.col(model_vertices_ + static_cast<Eigen::Index>(h)) =
        centroid / static_cast<double>(holes_[h].size());
  }
  return out;
}

const OptionTable<ExpressionFlowOptions>& expression_flow_option_table() {
  using O = ExpressionFlowOptions;
  static const OptionTable<O> table = {
      real_option<O>(
          "max_warp", "max-warp", "Maximal warp (cm)", "cm",
          "limit of the residual expression warp per vertex, on the face (§5.4); 0 for none",
          &O::max_residual_cm, 0, 100, 0, 10),
  };
  return table;
}

void ExpressionFlowOptions::validate() const {
  validate_options(expression_flow_option_table(), *this, "expression flow");
}

FlowMesh build_flow_mesh(const FlowTopology& topology, const FlowFaces& faces,
                         const ExpressionFlowOptions& options) {
  options.validate();
  const Eigen::Matrix3Xd source = topology.with_caps(faces.source_shape);
  const Eigen::Matrix3Xd target = topology.with_caps(faces.target_shape);
  const Eigen::Matrix2Xd source_in_source = project(faces.source_pose, source);
  const Eigen::Matrix2Xd source_at_target_pose = project(faces.target_pose, source);
  const Eigen::Matrix2Xd target_at_target_pose = project(faces.target_pose, target);
  const Eigen::Matrix3d rotation = rotation_matrix(faces.target_pose);
  const double limit_px = options.max_residual_cm * faces.target_pose.scale;
  const double aspect = faces.target_pose.pixel_aspect;

  FlowMesh mesh;
  mesh.source = source_in_source;
  mesh.target.resize(3, target.cols());
  for (Eigen::Index v = 0; v < target.cols(); ++v) {
    Eigen::Vector2d residual = target_at_target_pose.col(v) - source_at_target_pose.col(v);
    // The limit is a length on the face (cm × scale, square pixels): measured on non-square
    // frame pixels it would stretch with the aspect, so x is made square and back around it.
    if (aspect != 1) residual.x() *= aspect;
    residual = limit_residual(residual, limit_px);
    if (aspect != 1) residual.x() /= aspect;
    mesh.target.col(v).head<2>() = source_at_target_pose.col(v) + residual;
    mesh.target(2, v) = (rotation * target.col(v)).z();
  }
  return mesh;
}

FlowMesh scaled_flow_mesh(FlowMesh mesh, double scale_x, double scale_y) {
  mesh.target.row(0) *= scale_x;
  mesh.target.row(1) *= scale_y;
  mesh.source.row(0) *= scale_x;
  mesh.source.row(1) *= scale_y;
  return mesh;
}

Rect flow_mesh_bounds(const FlowMesh& mesh, const Rect& frame) {
  if (mesh.target.cols() == 0 || !mesh.target.allFinite()) return {0, 0, 0, 0};
  const Eigen::Vector2d low = mesh.target.topRows<2>().rowwise().minCoeff();
  const Eigen::Vector2d high = mesh.target.topRows<2>().rowwise().maxCoeff();
  // Clamp before converting: a face far outside the frame must not overflow an int.
  const auto clamp = [](double value, int lo, int hi) {
    return static_cast<int>(std::clamp(value, static_cast<double>(lo), static_cast<double>(hi)));
  };
  const int x0 = clamp(std::floor(low.x()) - 1, frame.x, frame.x + frame.width);
  const int y0 = clamp(std::floor(low.y()) - 1, frame.y, frame.y + frame.height);
  const int x1 = clamp(std::ceil(high.x()) + 1, frame.x, frame.x + frame.width);
  const int y1 = clamp(std::ceil(high.y()) + 1, frame.y, frame.y + frame.height);
  if (x1 <= x0 || y1 <= y0) return {x0, y0, 0, 0};
  return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

// The flow over `roi`, every pixel of it rasterised.
void draw_flow(const FlowTopology& topology, const FlowMesh& mesh, const ImageView& flow,
               const Rect& roi, const TriangleBins* bins) {
  // Two pixels more on each side, so that a silhouette pixel finds the same neighbours
  // whatever the ROI (tiles give the pixels of the whole).
  constexpr int kMargin = 2;
  const Rect region{roi.x - kMargin, roi.y - kMargin, roi.width + 2 * kMargin,
                    roi.height + 2 * kMargin};
  RasterOptions raster_options;
  raster_options.coverage = true;
  raster_options.bins = bins;
  const Raster raster = rasterize(mesh.target, topology.triangles(), region, raster_options);

  const auto displacement_at = [&](int rx, int ry) -> Eigen::Vector2d {
    const size_t index = static_cast<size_t>(ry) * raster.width + rx;
    const int t = raster.triangle[index];
    const Eigen::Vector3f& w = raster.weights[index];
    const Eigen::Matrix3Xi& triangles = topology.triangles();
    const Eigen::Vector2d sample = w.x() * mesh.source.col(triangles(0, t)) +
                                   w.y() * mesh.source.col(triangles(1, t)) +
                                   w.z() * mesh.source.col(triangles(2, t));
    return sample - Eigen::Vector2d(region.x + rx + 0.5, region.y + ry + 0.5);
  };

  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    float* out = flow.pixel(roi.x, y);
    for (int x = roi.x; x < roi.x + roi.width; ++x, out += flow.channels) {
      const int rx = x - region.x, ry = y - region.y;
      float matte = raster.coverage_fraction(rx, ry);
      Eigen::Vector2d displacement = Eigen::Vector2d::Zero();
      if (raster.covered(rx, ry)) {
        displacement = displacement_at(rx, ry);
      } else if (matte > 0) {
        // The centre is outside the mesh: the mean of the covered neighbours, within 1 px,
        // else within 2 px; a sliver with none is dropped from the matte.
        bool found = false;
        for (int radius = 1; radius <= kMargin && !found; ++radius) {
          int count = 0;
          for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx)
              if (raster.covered(rx + dx, ry + dy)) {
                displacement += displacement_at(rx + dx, ry + dy);
                ++count;
              }
          if (count > 0) {
            displacement /= count;
            found = true;
          }
        }
        if (!found) matte = 0;
      }
      out[0] = static_cast<float>(displacement.x());
      out[1] = static_cast<float>(displacement.y());
      out[2] = 0.0f;
      out[3] = matte;
    }
  }
}

// Frame t's flow is (0, 0, 0, 0) where no face is; channels past A are left as they are.
void clear_flow(const ImageView& flow, int x0, int x1, int y) {
  for (float* out = flow.pixel(x0, y); x0 < x1; ++x0, out += flow.channels)
    std::fill(out, out + 4, 0.0f);
}

}  // namespace

void render_expression_flow(const FlowTopology& topology, const FlowMesh& mesh,
                            const ImageView& flow, const Rect& roi, const TriangleBins* bins) {
  if (flow.channels < 4) throw Error({}, "flow: the flow image needs 4 channels (R, G, B, A)");
  if (!contains(flow.bounds, roi))
    throw Error({}, "flow: the region of interest lies outside the flow image");
  if (mesh.target.cols() != topology.vertex_count() ||
      mesh.source.cols() != topology.vertex_count())
    throw Error({}, "flow: the flow mesh does not match the topology");
  if (is_empty(roi)) return;

  // Beyond the face's box no sub-sample is covered: the matte, and so the flow, is 0. Only
  // the face's pixels are rasterised, so the cost follows the face, not the frame. The bins
  // know the box (made once per frame, not per tile); without them it is the vertices' box,
  // a pixel wider. A mesh with a corner that is not finite is drawn whole, as it was.
  const std::optional<Rect> reach =
      bins ? bins->reach()
           : (mesh.target.allFinite() ? std::optional<Rect>(flow_mesh_bounds(mesh, roi))
                                      : std::nullopt);
  const Rect face = reach ? intersect(roi, *reach) : roi;
  const int roi_x1 = roi.x + roi.width;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    if (is_empty(face) || y < face.y || y >= face.y + face.height) {
      clear_flow(flow, roi.x, roi_x1, y);
    } else {
      clear_flow(flow, roi.x, face.x, y);
      clear_flow(flow, face.x + face.width, roi_x1, y);
    }
  }
  if (!is_empty(face)) draw_flow(topology, mesh, flow, face, bins);
}

}  // namespace mien
