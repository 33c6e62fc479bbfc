#include "mien/base/provenance.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/remembered_checksum.hpp"

namespace mien {

namespace fs = std::filesystem;

FileReference reference_to(const std::string& path) { return {path, crc32_of_file(path)}; }

namespace {

// A file a sidecar may lead to: a regular file, not one of the kernel's (whose bytes are the
// reader's environment or the machine's state, not a shot's). Its size is matches_reference's.
bool followable(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return false;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  for (const char* kernel : {"/proc", "/sys", "/dev"}) {
    const fs::path root(kernel);
    const auto [end, ignored] =
        std::mismatch(root.begin(), root.end(), absolute.begin(), absolute.end());
    if (end == root.end()) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> locate_reference(const FileReference& reference,
                                            const std::string& sidecar_path) {
  if (reference.path.empty()) return std::nullopt;
  const fs::path recorded(reference.path);
  if (followable(recorded)) return reference.path;
  if (recorded.is_absolute()) return std::nullopt;
  // Made elsewhere (another working folder, a farm node): beside the sidecar, as the files of
  // one shot usually are.
  const fs::path beside = fs::path(sidecar_path).parent_path() / recorded;
  if (followable(beside)) return beside.string();
  return std::nullopt;
}

bool matches_reference(const FileReference& reference, const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error || size > kMaxReferencedBytes) return false;
  // Remembered: a plug-in checks its sidecars' references on every render call (each tile).
  return remembered_crc32_of_file(path) == reference.checksum;
}

std::string locate_verified_reference(const FileReference& reference,
                                      const std::string& sidecar_path, const std::string& field,
                                      const std::string& what, const std::string& remedy) {
  const std::optional<std::string> found = locate_reference(reference, sidecar_path);
  if (!found)
    throw Error({sidecar_path, {}, field + ".file"},
                what + " (" + reference.path + ") is not found; " + remedy);
  if (!matches_reference(reference, *found))
    throw Error({sidecar_path, {}, field + ".checksum"},
                what + " (" + *found + ") has changed since; " + remedy);
  return *found;
}

void require_fresh(const FileReference& reference, const std::string& sidecar_path,
                   const std::string& field, const std::string& remedy) {
  const std::optional<std::string> found = locate_reference(reference, sidecar_path);
  if (!found) return;
  // The file's present checksum is not said: the sidecar, not the user, named the file.
  if (!matches_reference(reference, *found))
    throw Error({sidecar_path, {}, field}, "stale: made from " + *found + " with checksum " +
                                               hex32(reference.checksum) +
                                               ", and that file has changed since: " + remedy);
}

}  // namespace mien
