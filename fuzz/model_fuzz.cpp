// libFuzzer target: the model file reader must turn any bytes into either a model or a
// mien::Error, never a crash, a hang, an undefined behaviour or another exception.
//
// Each input is read twice: as it is (the header's checks, the size and checksum
// refusals), and with the header's payload size and CRC-32 rewritten to match the bytes
// after it. A fuzzer cannot forge a CRC-32, so without the second read no mutation would
// get past the checksum to what follows it: the metadata JSON, the counts, the vertex ids
// and the non-finite numbers.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/model/model_file.hpp"

namespace {

// Offsets in the 72-byte header (docs/formats.md).
constexpr size_t kCrcOffset = 60;
constexpr size_t kPayloadBytesOffset = 64;
constexpr size_t kHeaderBytes = 72;

void read(const std::string& bytes) {
  try {
    mien::parse_face_model(bytes, "fuzz-input");
  } catch (const mien::Error&) {
    // A clear refusal is the expected outcome for malformed input.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  read(bytes);
  if (bytes.size() >= kHeaderBytes) {
    const uint64_t payload = bytes.size() - kHeaderBytes;
    const uint32_t crc = mien::crc32_of(bytes.data() + kHeaderBytes, payload);
    std::memcpy(&bytes[kPayloadBytesOffset], &payload, sizeof payload);
    std::memcpy(&bytes[kCrcOffset], &crc, sizeof crc);
    read(bytes);
  }
  return 0;
}
