#include "mien/base/provenance.hpp"

#include <filesystem>
#include <system_error>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"

namespace mien {

namespace fs = std::filesystem;

FileReference reference_to(const std::string& path) { return {path, crc32_of_file(path)}; }

std::optional<std::string> locate_reference(const FileReference& reference,
                                            const std::string& sidecar_path) {
  if (reference.path.empty()) return std::nullopt;
  std::error_code error;
  const fs::path recorded(reference.path);
  if (fs::is_regular_file(recorded, error)) return reference.path;
  if (recorded.is_absolute()) return std::nullopt;
  // Made elsewhere (another working folder, a farm node): beside the sidecar, as the files of
  // one shot usually are.
  const fs::path beside = fs::path(sidecar_path).parent_path() / recorded;
  if (fs::is_regular_file(beside, error)) return beside.string();
  return std::nullopt;
}

void require_fresh(const FileReference& reference, const std::string& sidecar_path,
                   const std::string& field, const std::string& remedy) {
  const std::optional<std::string> found = locate_reference(reference, sidecar_path);
  if (!found) return;
  const uint32_t now = crc32_of_file(*found);
  if (now != reference.checksum)
    throw Error({sidecar_path, {}, field},
                "stale: made from " + *found + " with checksum " + hex32(reference.checksum) +
                    ", which has " + hex32(now) + " now (it changed since): " + remedy);
}

}  // namespace mien
