#include "mien/base/checksum.hpp"

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "mien/base/error.hpp"

namespace mien {

uint32_t crc32_of(const void* data, size_t size) {
  return static_cast<uint32_t>(crc32_z(0, static_cast<const Bytef*>(data), size));
}

uint32_t crc32_of_file(const std::string& path) {
  // As base/text_file.cpp words it: a directory opens as a stream and fails only on reading.
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw Error({path, {}, {}}, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path, {}, {}}, "cannot open to checksum");
  uLong crc = crc32_z(0, nullptr, 0);
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    crc = crc32_z(crc, reinterpret_cast<const Bytef*>(buffer.data()),
                  static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw Error({path, {}, {}}, "read failed while checksumming");
  return static_cast<uint32_t>(crc);
}

std::string hex32(uint32_t value) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", value);
  return text;
}

uint32_t parse_hex32(const std::string& text, const std::string& file, const std::string& field) {
  if (text.size() != 8 || text.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw Error({file, {}, field}, "'" + text + "' is not a checksum (8 lowercase hex digits)");
  return static_cast<uint32_t>(std::stoul(text, nullptr, 16));
}

}  // namespace mien
