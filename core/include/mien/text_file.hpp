// Whole-file reads for the sidecar parsers, which parse from memory (so the fuzzers and the
// OFX plugins can hand them text directly).
#pragma once

#include <string>

namespace mien {

// The file's bytes; throws mien::Error naming the file when it cannot be opened or read.
std::string read_text_file(const std::string& path);

}  // namespace mien
