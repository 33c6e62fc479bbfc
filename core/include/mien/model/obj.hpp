// Wavefront OBJ: the vertices and polygons of the ICT-FaceKit meshes on input, and a
// triangle mesh with normals on output (for inspection in any 3D viewer).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mien {

struct ObjMesh {
  Eigen::Matrix3Xf vertices;               // one column per `v` line, in file order
  std::vector<std::vector<int>> polygons;  // 0-based vertex indices of each `f` line
};

// Reads `v` and `f` lines; texture coordinates, normals and materials are skipped.
// Throws mien::Error naming the file and line on malformed input.
ObjMesh read_obj(const std::string& path);

// Writes vertices (3 × n, any units) and triangles (3 × m, 0-based) with per-vertex
// normals, atomically.
void write_obj(const std::string& path, const Eigen::Matrix3Xd& vertices,
               const Eigen::Matrix3Xi& triangles, const Eigen::Matrix3Xd& normals);

}  // namespace mien
