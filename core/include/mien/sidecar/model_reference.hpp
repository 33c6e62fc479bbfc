// The model a sidecar was made with, as the fit and the retime sidecars record it ("model":
// {"name", "checksum", "expression_modes", "identity_modes"}): written, read and compared in
// one place (core/src/sidecar/model_reference_json.hpp for the JSON).
#pragma once

#include <cstdint>
#include <string>

#include "mien/model/face_model.hpp"

namespace mien {

struct ModelReference {
  std::string name;       // the model's name, or the path it was read from: a label
  uint32_t checksum = 0;  // FaceModel::checksum()
  int expression_modes = 0;
  int identity_modes = 0;

  // `model` under the label `name`.
  static ModelReference of(const FaceModel& model, std::string name);
  // The same model: the checksum and both sizes agree (the name is only a label).
  bool same_as(const ModelReference& other) const;
  bool is(const FaceModel& model) const;
  // For messages: "'name' (crc32 727e5071, E=40, I=14)", or without the name when it has none.
  std::string describe() const;
};

}  // namespace mien
