// Reads the ICT-FaceKit "FaceXModel" folder (ICT Face Model Light, MIT): the generic
// neutral mesh, 100 identity PCA modes and 53 expression blendshapes, all as full OBJ
// meshes on one topology (centimetres), and the landmark vertices of vertex_indices.json.
// Only the chosen face region is kept: it is a prefix of the vertex list.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mien {

enum class FaceRegion {
  full,   // ICT's "full face area", vertices 0-9408: forehead to under the jaw, ear to ear
  narrow  // ICT's "narrow face area", vertices 0-6705
};
int region_vertex_count(FaceRegion region);
const char* region_name(FaceRegion region);

struct IctFaceKit {
  Eigen::Matrix3Xd neutral;                      // generic neutral mesh, region vertices
  std::vector<Eigen::Matrix3Xd> identity_modes;  // identityNNN.obj − neutral, weights ~ N(0, 1)
  std::vector<std::string> expression_names;     // vertex_indices.json["expressions"] order
  std::vector<Eigen::Matrix3Xd> expression_deltas;  // <name>.obj − neutral
  Eigen::Matrix3Xi triangles;                       // region polygons, quads split in two
  std::vector<int> landmarks_ibug68;                // vertex_indices.json["idx_to_landmark_verts"]
  std::vector<int> rigid_vertices;                  // region part of ["idx_to_rigid_verts"]
  std::vector<int> contour_right;                   // extended jawlines of the ICT README,
  std::vector<int> contour_left;                    //   ordered from the ear down to the chin
};

// Reads `identity_count` identity modes (the first ones, 0..100) and every expression.
// Files are read on all cores. Throws mien::Error naming the file on any fault.
IctFaceKit read_ict_facekit(const std::string& folder, FaceRegion region, int identity_count = 100);

}  // namespace mien
