// A sidecar's record of an input file, {"file": PATH, "checksum": "CRC-32 hex"}: written and
// read here once for every sidecar that records one (the fit's landmarks, the retime's fit).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "base/json_fields.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/provenance.hpp"

namespace mien {

inline nlohmann::json file_reference_json(const FileReference& reference) {
  return {{"file", reference.path}, {"checksum", hex32(reference.checksum)}};
}

// The reference in member `name` of `root`; errors name `name.file` or `name.checksum` of
// the sidecar `fields` reads.
inline FileReference read_file_reference(const json_fields::Fields& fields,
                                         const nlohmann::json& root, const std::string& name) {
  const nlohmann::json& record = fields.member(root, name, "");
  FileReference reference;
  reference.path = fields.text(record, "file", name);
  reference.checksum =
      parse_hex32(fields.text(record, "checksum", name), fields.file(), name + ".checksum");
  return reference;
}

}  // namespace mien
