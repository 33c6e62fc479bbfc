// Writes the model fuzzer's seeds into a folder: tiny model files of both layouts made by
// the real writer (write_face_model), and damaged copies of them with their checksum made
// valid again, so that each reaches one of the reader's later checks. Generated at fuzz
// time rather than committed, so the seeds always follow the writer's current format.
// Usage: model_fuzz_seeds DIR
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mien/base/checksum.hpp"
#include "mien/base/text_file.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/model_file.hpp"

namespace {

using mien::FaceModel;
using mien::FaceModelData;
using mien::ModelLayout;

constexpr size_t kMetadataBytesOffset = 56;  // the header's fields (docs/formats.md)
constexpr size_t kCrcOffset = 60;
constexpr size_t kPayloadBytesOffset = 64;
constexpr size_t kHeaderBytes = 72;
constexpr int kVertices = 4;

// Four vertices, two triangles, the 68 landmarks spread over the vertices, two named
// expressions and two training identities: every table of the format is non-empty.
FaceModel tiny_model(ModelLayout layout) {
  FaceModel model;
  FaceModelData data(model);
  const int modes = 3;
  data.layout() = layout;
  data.expression_modes() = modes;
  data.identity_modes() = modes;
  data.mean().resize(3 * kVertices);
  for (int k = 0; k < 3 * kVertices; ++k) data.mean()(k) = 0.5f * static_cast<float>(k % 5);
  const size_t core = layout == ModelLayout::bilinear ? size_t{3} * kVertices * modes * modes
                                                      : size_t{3} * kVertices * (2 * (modes - 1));
  data.core().resize(core);
  for (size_t k = 0; k < core; ++k) data.core()[k] = 0.25f * static_cast<float>(k % 7) - 0.5f;
  data.neutral_expression() = Eigen::VectorXd::Unit(modes, 0);
  data.expression_names() = {"mouthSmile_L", "jawOpen"};
  data.named_expressions() = Eigen::MatrixXd::Identity(2, modes);
  data.mean_identity() = Eigen::VectorXd::Unit(modes, 0);
  data.training_identities() = Eigen::MatrixXd::Constant(2, modes, 0.5);
  data.triangles().resize(3, 2);
  data.triangles() << 0, 0, 1, 2, 2, 3;
  for (int k = 0; k < 68; ++k) data.landmarks().push_back(k % kVertices);
  data.contour_right() = {0, 1};
  data.contour_left() = {2, 3};
  data.metadata_json() = R"({"source": "model_fuzz_seeds", "modes": [3, 3]})";
  return model;
}

uint32_t word_at(const std::string& bytes, size_t offset) {
  uint32_t value;
  std::memcpy(&value, &bytes[offset], sizeof value);
  return value;
}
void set_word(std::string& bytes, size_t offset, uint32_t value) {
  std::memcpy(&bytes[offset], &value, sizeof value);
}
// The payload size and CRC-32 made right for the bytes as they now are.
std::string resealed(std::string bytes) {
  const uint64_t payload = bytes.size() - kHeaderBytes;
  std::memcpy(&bytes[kPayloadBytesOffset], &payload, sizeof payload);
  set_word(bytes, kCrcOffset, mien::crc32_of(bytes.data() + kHeaderBytes, payload));
  return bytes;
}
// The metadata JSON replaced by `text` (space padded to a multiple of 4).
std::string with_metadata(const std::string& bytes, std::string text) {
  const uint32_t old_size = word_at(bytes, kMetadataBytesOffset);
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::string out = bytes.substr(0, kHeaderBytes) + text + bytes.substr(kHeaderBytes + old_size);
  set_word(out, kMetadataBytesOffset, static_cast<uint32_t>(text.size()));
  return resealed(out);
}

void save(const std::string& dir, const std::string& name, const std::string& bytes) {
  std::ofstream out(dir + "/" + name, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw std::runtime_error("cannot write " + dir + "/" + name);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: model_fuzz_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    const std::string scratch = dir + "/.model_fuzz_seeds.tmp";
    mien::write_face_model(scratch, tiny_model(ModelLayout::additive));
    const std::string additive = mien::read_text_file(scratch);
    mien::write_face_model(scratch, tiny_model(ModelLayout::bilinear));
    const std::string bilinear = mien::read_text_file(scratch);
    std::remove(scratch.c_str());
    mien::parse_face_model(bilinear, "bilinear seed");  // both must be valid models
    mien::parse_face_model(additive, "additive seed");

    save(dir, "tiny-bilinear.mienmodel", bilinear);
    save(dir, "tiny-additive.mienmodel", additive);
    save(dir, "truncated-in-core.mienmodel", bilinear.substr(0, bilinear.size() / 2));
    save(dir, "header-only.mienmodel", bilinear.substr(0, kHeaderBytes));
    // The tables sit at the end: contour chains (2 + 2 ids), before them the 68 landmarks.
    std::string damaged = bilinear;
    set_word(damaged, damaged.size() - 4 * (4 + 68), kVertices);  // landmark 0 = vertex N
    save(dir, "landmark-id-out-of-range.mienmodel", resealed(damaged));
    damaged = bilinear;
    const float nan = std::nanf("");
    std::memcpy(&damaged[kHeaderBytes + word_at(bilinear, kMetadataBytesOffset)], &nan, 4);
    save(dir, "nan-in-mean.mienmodel", resealed(damaged));
    damaged = bilinear;
    set_word(damaged, 8 + 4 * 8, 67);  // landmark_count: the table keeps its 68 entries
    save(dir, "landmark-count-67.mienmodel", resealed(damaged));
    save(dir, "metadata-not-json.mienmodel", with_metadata(bilinear, "{\"expression_names\": ["));
    save(dir, "metadata-names-not-strings.mienmodel",
         with_metadata(bilinear, R"({"expression_names": [1, 2]})"));
    // Nested about 30,000 deep inside the fuzzer's 64 KiB length limit (docs/reliability.md).
    const std::string deep = R"({"expression_names": ["mouthSmile_L", "jawOpen"], "x": )" +
                             std::string(30000, '[') + std::string(30000, ']') + "}";
    save(dir, "metadata-nested-30000-deep.mienmodel", with_metadata(bilinear, deep));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "model_fuzz_seeds: %s\n", error.what());
    return 1;
  }
  return 0;
}
