// Whole-file reads for the sidecar parsers, which parse from memory (so the fuzzers and the
// OFX plugins can hand them text directly), and for the model file.
#pragma once

#include <cstdint>
#include <string>

namespace mien {

// The size limits of whole-file reads (docs/reliability.md, "Input sizes"): far above any
// file mien writes (a 100,000-frame landmark track is about 300 MB, the default model
// 60 MB), low enough that a wrong file (/dev/zero, a disk image) fails at once.
constexpr uint64_t kMaxTextFileBytes = 1ull << 30;   // JSON sidecars, edits, .pts files
constexpr uint64_t kMaxModelFileBytes = 4ull << 30;  // .mienmodel

// The file's bytes. Throws mien::Error naming the file when it cannot be opened or read,
// is a directory or a device (a FIFO, e.g. a shell's <(...), is read), or holds more than
// `max_bytes`.
std::string read_text_file(const std::string& path, uint64_t max_bytes = kMaxTextFileBytes);

}  // namespace mien
