#include "mien/model/obj.hpp"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

// A cursor over one line of text; fields are separated by spaces or tabs.
struct LineCursor {
  const char* at;
  const char* end;

  void skip_blanks() {
    while (at < end && (*at == ' ' || *at == '\t' || *at == '\r')) ++at;
  }
  bool done() {
    skip_blanks();
    return at >= end;
  }
  bool read_float(float& value) {
    skip_blanks();
    auto [next, error] = std::from_chars(at, end, value);
    if (error != std::errc()) return false;
    at = next;
    return true;
  }
  // A face corner "v", "v/vt", "v//vn" or "v/vt/vn": returns v (1-based, or negative relative).
  bool read_corner(long& vertex) {
    skip_blanks();
    auto [next, error] = std::from_chars(at, end, vertex);
    if (error != std::errc()) return false;
    at = next;
    while (at < end && *at != ' ' && *at != '\t' && *at != '\r') ++at;
    return true;
  }
};

}  // namespace

ObjMesh read_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path, {}, {}}, "cannot open OBJ file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};

  std::vector<float> coordinates;
  ObjMesh mesh;
  size_t line_number = 0;
  const char* at = text.data();
  const char* const text_end = text.data() + text.size();
  while (at < text_end) {
    const char* line_end = static_cast<const char*>(std::memchr(at, '\n', text_end - at));
    if (!line_end) line_end = text_end;
    ++line_number;
    LineCursor cursor{at, line_end};
    auto fail = [&](const std::string& what) {
      throw Error({path, {}, "line " + std::to_string(line_number)}, what);
    };
    if (line_end - at >= 2 && at[0] == 'v' && (at[1] == ' ' || at[1] == '\t')) {
      cursor.at += 2;
      float xyz[3];
      for (float& value : xyz)
        if (!cursor.read_float(value)) fail("vertex needs three numbers");
      coordinates.insert(coordinates.end(), xyz, xyz + 3);
    } else if (line_end - at >= 2 && at[0] == 'f' && (at[1] == ' ' || at[1] == '\t')) {
      cursor.at += 2;
      std::vector<int> polygon;
      const long known = static_cast<long>(coordinates.size() / 3);
      while (!cursor.done()) {
        long index = 0;
        if (!cursor.read_corner(index)) fail("face corner is not a vertex index");
        const long zero_based = index > 0 ? index - 1 : known + index;
        if (index == 0 || zero_based < 0 || zero_based >= known)
          fail("face refers to vertex " + std::to_string(index) + " of " + std::to_string(known));
        polygon.push_back(static_cast<int>(zero_based));
      }
      if (polygon.size() < 3) fail("face has fewer than three corners");
      mesh.polygons.push_back(std::move(polygon));
    }
    at = line_end + 1;
  }
  mesh.vertices = Eigen::Map<const Eigen::Matrix3Xf>(
      coordinates.data(), 3, static_cast<Eigen::Index>(coordinates.size() / 3));
  return mesh;
}

void write_obj(const std::string& path, const Eigen::Matrix3Xd& vertices,
               const Eigen::Matrix3Xi& triangles, const Eigen::Matrix3Xd& normals) {
  std::ostringstream out;
  out << "# written by mien\n";
  char line[128];
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) {
    std::snprintf(line, sizeof line, "v %.6g %.6g %.6g\n", vertices(0, i), vertices(1, i),
                  vertices(2, i));
    out << line;
  }
  for (Eigen::Index i = 0; i < normals.cols(); ++i) {
    std::snprintf(line, sizeof line, "vn %.5f %.5f %.5f\n", normals(0, i), normals(1, i),
                  normals(2, i));
    out << line;
  }
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    const int a = triangles(0, t) + 1, b = triangles(1, t) + 1, c = triangles(2, t) + 1;
    std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c);
    out << line;
  }
  write_file_atomic(path, out.str());
}

}  // namespace mien
