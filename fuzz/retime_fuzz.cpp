// libFuzzer target: the retime sidecar JSON parser must turn any input into either a value or a
// mien::Error, never a crash, a hang, an undefined behaviour or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mien/base/error.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mien::parse_retime_sidecar(text, "fuzz-input");
  } catch (const mien::Error&) {
    // A clear refusal is the expected outcome for malformed input.
  }
  return 0;
}
