// CRC-32 (zlib's polynomial), written as 8 lowercase hex digits: identifies a model file's
// payload and the input files a sidecar was made from.
#pragma once

#include <cstdint>
#include <string>

namespace mien {

uint32_t crc32_of(const void* data, size_t size);
// Of a whole file's bytes; throws mien::Error naming the file when it cannot be read.
uint32_t crc32_of_file(const std::string& path);
std::string hex32(uint32_t value);
// Parses 8 hex digits; throws mien::Error with `context` when the text is not that.
uint32_t parse_hex32(const std::string& text, const std::string& file, const std::string& field);

}  // namespace mien
