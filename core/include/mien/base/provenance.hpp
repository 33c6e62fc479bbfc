// What a sidecar was made from, and whether that is still what is on disk. Every sidecar
// records its input files as a path (as the user gave it) and the CRC-32 of the file's
// bytes; a consumer checks the record against the file before it relies on the sidecar, so
// that a stale sidecar (its input re-tracked or re-fitted since) is reported, not used.
//
// Rule (docs/reliability.md, "Stale sidecars"): a recorded input whose file exists and has
// other bytes makes the sidecar stale, an error naming both files; an input that cannot be
// found is not checked (sidecars travel without their inputs, to a farm or an archive). A
// relative path is looked up from the current folder, then from the sidecar's folder.
//
// Sidecars travel between machines and people, so a path in one is not the user's word
// (docs/reliability.md, "References"): a referenced file is read only to compare its
// checksum, and parsed only once it matches; only a regular file of at most
// kMaxReferencedBytes, outside /proc, /sys and /dev, is followed; and a file that does not
// match is said to have changed, never what it holds or its checksum.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace mien {

struct FileReference {
  std::string path;       // as recorded
  uint32_t checksum = 0;  // CRC-32 of the file's bytes when the sidecar was made
};

// The largest file a reference is followed to: a track or fit of 20,000 frames is about
// 30 MB, the default model file 60 MB.
constexpr std::uintmax_t kMaxReferencedBytes = std::uintmax_t{1} << 30;

// The reference to the file at `path` as it is now (throws mien::Error naming it when it
// cannot be read).
FileReference reference_to(const std::string& path);

// Where the recorded file is now, by the rule above; nothing when it cannot be found.
std::optional<std::string> locate_reference(const FileReference& reference,
                                            const std::string& sidecar_path);

// Whether the file at `path` (one locate_reference() found) holds the recorded bytes. A
// file over kMaxReferencedBytes does not, and is not read.
bool matches_reference(const FileReference& reference, const std::string& path);

// Where the recorded file is now, for a consumer that will parse it: throws mien::Error naming
// the sidecar and `field` when it cannot be found, or holds other bytes than recorded. `what`
// names the file in the message ("the track it was fitted to"); `remedy` ends it.
std::string locate_verified_reference(const FileReference& reference,
                                      const std::string& sidecar_path, const std::string& field,
                                      const std::string& what, const std::string& remedy);

// Throws mien::Error naming the sidecar (`sidecar_path`, field `field`) and the input when
// the input exists with other bytes. `remedy` ends the message ("run `mien fit` again").
void require_fresh(const FileReference& reference, const std::string& sidecar_path,
                   const std::string& field, const std::string& remedy);

}  // namespace mien
