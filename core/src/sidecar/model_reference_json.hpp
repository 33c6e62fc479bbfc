// A sidecar's record of its model, {"name", "checksum": "CRC-32 hex", "expression_modes",
// "identity_modes"}: written and read here once for every sidecar that records one (the
// fit's, the retime's).
#pragma once

#include <nlohmann/json.hpp>

#include "base/json_fields.hpp"
#include "mien/base/checksum.hpp"
#include "mien/sidecar/model_reference.hpp"

namespace mien {

inline nlohmann::json model_reference_json(const ModelReference& model) {
  return {{"name", model.name},
          {"checksum", hex32(model.checksum)},
          {"expression_modes", model.expression_modes},
          {"identity_modes", model.identity_modes}};
}

// The member "model" of `root`; errors name "model.FIELD" of the sidecar `fields` reads.
inline ModelReference read_model_reference(const json_fields::Fields& fields,
                                           const nlohmann::json& root) {
  const nlohmann::json& record = fields.member(root, "model", "");
  ModelReference model;
  model.name = fields.text(record, "name", "model");
  model.checksum =
      parse_hex32(fields.text(record, "checksum", "model"), fields.file(), "model.checksum");
  model.expression_modes = fields.integer(record, "expression_modes", "model");
  if (model.expression_modes < 1) fields.fail("model.expression_modes", "must be positive");
  model.identity_modes = fields.integer(record, "identity_modes", "model");
  if (model.identity_modes < 1) fields.fail("model.identity_modes", "must be positive");
  return model;
}

}  // namespace mien
