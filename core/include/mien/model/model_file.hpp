// The model file (.mienmodel), version 1: a little-endian binary file documented in
// docs/formats.md. A fixed 72-byte header (magic, version, layout, sizes, units, payload
// size and CRC-32), then the payload: metadata JSON, s̄, the core, the expression and
// identity coefficient tables, triangles, landmarks and contour chains.
#pragma once

#include <string>

#include "mien/model/face_model.hpp"

namespace mien {

// Throws mien::Error naming the file and the fault: not a model file (magic), a version
// this build does not read, sizes that do not add up to the file's size, a truncated
// file, a checksum mismatch, or indices outside the mesh.
FaceModel read_face_model(const std::string& path);
// The same from the file's bytes in memory (the fuzzer's entry point); `name` stands for
// the file in error messages.
FaceModel parse_face_model(const std::string& bytes, const std::string& name);

// Writes atomically (temporary file, then rename).
void write_face_model(const std::string& path, const FaceModel& model);

}  // namespace mien
