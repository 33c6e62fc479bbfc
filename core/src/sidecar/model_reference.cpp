#include "mien/sidecar/model_reference.hpp"

#include <utility>

#include "mien/base/checksum.hpp"

namespace mien {

ModelReference ModelReference::of(const FaceModel& model, std::string name) {
  return {std::move(name), model.checksum(), model.expression_modes(), model.identity_modes()};
}

bool ModelReference::same_as(const ModelReference& other) const {
  return checksum == other.checksum && expression_modes == other.expression_modes &&
         identity_modes == other.identity_modes;
}

bool ModelReference::is(const FaceModel& model) const { return same_as(of(model, "")); }

std::string ModelReference::describe() const {
  return (name.empty() ? "" : "'" + name + "' ") + "(crc32 " + hex32(checksum) +
         ", E=" + std::to_string(expression_modes) + ", I=" + std::to_string(identity_modes) + ")";
}

}  // namespace mien
