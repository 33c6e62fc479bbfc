#include "mien/model/model_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/json_fields.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"

namespace mien {
namespace {

constexpr char kMagic[8] = {'M', 'I', 'E', 'N', 'M', 'D', 'L', '\0'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kUnitCentimetre = 1;

// The fixed header; every field is little-endian, 72 bytes in all.
struct Header {
  char magic[8];
  uint32_t version;
  uint32_t layout;
  uint32_t vertex_count;             // N
  uint32_t expression_modes;         // E
  uint32_t identity_modes;           // I
  uint32_t named_expression_count;   // rows of the named-expression table
  uint32_t training_identity_count;  // rows of the training-identity table
  uint32_t triangle_count;
  uint32_t landmark_count;
  uint32_t contour_right_count;
  uint32_t contour_left_count;
  uint32_t length_unit;     // 1 = centimetre
  uint32_t metadata_bytes;  // JSON text, padded with spaces to a multiple of 4
  uint32_t payload_crc32;   // CRC-32 (zlib) of every byte after the header
  uint64_t payload_bytes;
};
static_assert(sizeof(Header) == 72, "the header layout is part of the file format");

uint64_t core_floats(const Header& h) {
  const uint64_t rows = 3ull * h.vertex_count;
  if (h.layout == static_cast<uint32_t>(ModelLayout::bilinear))
    return rows * h.expression_modes * h.identity_modes;
  return rows * ((h.expression_modes - 1ull) + (h.identity_modes - 1ull));
}

uint64_t expected_payload(const Header& h) {
  const uint64_t floats = 3ull * h.vertex_count + core_floats(h) +
                          h.expression_modes * (1ull + h.named_expression_count) +
                          h.identity_modes * (1ull + h.training_identity_count);
  const uint64_t ints =
      3ull * h.triangle_count + h.landmark_count + h.contour_right_count + h.contour_left_count;
  return h.metadata_bytes + 4 * (floats + ints);
}

class Writer {
 public:
  void bytes(const void* data, size_t count) {
    const char* p = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), p, p + count);
  }
  void floats(const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const float value = static_cast<float>(v(i));
      bytes(&value, 4);
    }
  }
  void ints(const int* data, size_t count) {
    for (size_t i = 0; i < count; ++i) {
      const uint32_t value = static_cast<uint32_t>(data[i]);
      bytes(&value, 4);
    }
  }
  std::string& buffer() { return buffer_; }

 private:
  std::string buffer_;
};

class Reader {
 public:
  Reader(const char* data, size_t size, const std::string& path)
      : at_(data), end_(data + size), path_(path) {}
  void bytes(void* out, size_t count, const char* section) {
    if (static_cast<size_t>(end_ - at_) < count)
      throw Error({path_, {}, section}, "file ends inside this section (truncated)");
    std::memcpy(out, at_, count);
    at_ += count;
  }
  void floats(double* out, size_t count, const char* section) {
    for (size_t i = 0; i < count; ++i) {
      float value;
      bytes(&value, 4, section);
      out[i] = value;
    }
  }
  void floats(float* out, size_t count, const char* section) { bytes(out, 4 * count, section); }
  std::vector<int> ints(size_t count, uint32_t below, const char* section) {
    std::vector<int> values(count);
    for (size_t i = 0; i < count; ++i) {
      uint32_t value;
      bytes(&value, 4, section);
      if (value >= below)
        throw Error({path_, {}, section}, "index " + std::to_string(value) + " is outside the " +
                                              std::to_string(below) + " vertices");
      values[i] = static_cast<int>(value);
    }
    return values;
  }

 private:
  const char* at_;
  const char* end_;
  std::string path_;
};

}  // namespace

void write_face_model(const std::string& path, const FaceModel& model) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.layout = static_cast<uint32_t>(model.layout());
  h.vertex_count = model.vertex_count();
  h.expression_modes = model.expression_modes();
  h.identity_modes = model.identity_modes();
  h.named_expression_count = static_cast<uint32_t>(model.expression_names().size());
  h.training_identity_count = model.training_identity_count();
  h.triangle_count = static_cast<uint32_t>(model.triangles().cols());
  h.landmark_count = static_cast<uint32_t>(model.landmarks_ibug68().size());
  h.contour_right_count = static_cast<uint32_t>(model.contour_right().size());
  h.contour_left_count = static_cast<uint32_t>(model.contour_left().size());
  h.length_unit = kUnitCentimetre;

  // The expression names travel in the metadata JSON, under "expression_names".
  nlohmann::json meta = model.metadata_json().empty()
                            ? nlohmann::json::object()
                            : nlohmann::json::parse(model.metadata_json());
  meta["expression_names"] = model.expression_names();
  std::string metadata = meta.dump(1);
  metadata.resize((metadata.size() + 3) / 4 * 4, ' ');
  h.metadata_bytes = static_cast<uint32_t>(metadata.size());

  Writer w;
  w.bytes(&h, sizeof h);
  w.bytes(metadata.data(), metadata.size());
  w.bytes(model.mean_values().data(), 4 * model.mean_values().size());
  w.bytes(model.core_values().data(), 4 * model.core_values().size());
  w.floats(model.neutral_expression());
  for (int k = 0; k < static_cast<int>(h.named_expression_count); ++k)
    w.floats(model.named_expression(k));
  w.floats(model.mean_identity());
  for (int i = 0; i < model.training_identity_count(); ++i) w.floats(model.training_identity(i));
  w.ints(model.triangles().data(), model.triangles().size());
  w.ints(model.landmarks_ibug68().data(), model.landmarks_ibug68().size());
  w.ints(model.contour_right().data(), model.contour_right().size());
  w.ints(model.contour_left().data(), model.contour_left().size());

  std::string& buffer = w.buffer();
  Header* header = reinterpret_cast<Header*>(buffer.data());
  header->payload_bytes = buffer.size() - sizeof(Header);
  header->payload_crc32 = crc32_of(buffer.data() + sizeof(Header), header->payload_bytes);
  write_file_atomic(path, buffer);
}

FaceModel read_face_model(const std::string& path) {
  return parse_face_model(read_text_file(path, kMaxModelFileBytes), path);
}

FaceModel parse_face_model(const std::string& buffer, const std::string& path) {

  Header h{};
  if (buffer.size() < sizeof h)
    throw Error({path, {}, "header"}, "file is shorter than the 72-byte header (truncated)");
  std::memcpy(&h, buffer.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
    throw Error({path, {}, "magic"}, "not a Mien model file");
  if (h.version != kVersion)
    throw Error({path, {}, "version"}, "model file version " + std::to_string(h.version) +
                                           ", this build reads version " +
                                           std::to_string(kVersion));
  if (h.layout > static_cast<uint32_t>(ModelLayout::additive))
    throw Error({path, {}, "layout"}, "unknown layout " + std::to_string(h.layout));
  if (h.length_unit != kUnitCentimetre)
    throw Error({path, {}, "length_unit"}, "unknown unit " + std::to_string(h.length_unit));
  if (h.vertex_count == 0 || h.expression_modes == 0 || h.identity_modes == 0 ||
      h.vertex_count > (1u << 24) || h.expression_modes > 4096 || h.identity_modes > 4096 ||
      h.metadata_bytes % 4 != 0)
    throw Error({path, {}, "header"}, "sizes are out of range");
  // What the consumers index without checking: the fitter and tracker the 68 iBUG
  // landmarks, the contour step both jaw-line chains, the renderers the triangles.
  if (h.landmark_count != 68)
    throw Error({path, {}, "landmark_count"},
                std::to_string(h.landmark_count) + " landmarks; a model has the 68 of iBUG-68");
  if (h.contour_right_count == 0 || h.contour_left_count == 0)
    throw Error({path, {}, "contour_right_count"}, "a jaw-line contour chain is empty");
  if (h.triangle_count == 0)
    throw Error({path, {}, "triangle_count"}, "the model has no triangles");
  if (h.named_expression_count > 4096 || h.training_identity_count > 4096)
    throw Error({path, {}, "header"}, "sizes are out of range");
  const uint64_t payload = buffer.size() - sizeof h;
  if (h.payload_bytes != payload)
    throw Error({path, {}, "payload_bytes"}, "header announces " + std::to_string(h.payload_bytes) +
                                                 " payload bytes, the file holds " +
                                                 std::to_string(payload) +
                                                 " (truncated or padded)");
  if (expected_payload(h) != payload)
    throw Error({path, {}, "header"},
                "sizes do not add up: they need " + std::to_string(expected_payload(h)) +
                    " payload bytes, the file holds " + std::to_string(payload));
  const uint32_t crc = crc32_of(buffer.data() + sizeof h, payload);
  if (crc != h.payload_crc32)
    throw Error({path, {}, "payload_crc32"}, "checksum mismatch: the file is corrupted");

  FaceModel model;
  FaceModelData data(model);
  Reader r(buffer.data() + sizeof h, payload, path);
  data.layout() = static_cast<ModelLayout>(h.layout);
  data.expression_modes() = static_cast<int>(h.expression_modes);
  data.identity_modes() = static_cast<int>(h.identity_modes);
  data.checksum() = crc;
  data.metadata_json().resize(h.metadata_bytes);
  r.bytes(data.metadata_json().data(), h.metadata_bytes, "metadata");
  try {
    const auto meta = json_fields::parse_text(data.metadata_json(), path);
    data.expression_names() = meta.at("expression_names").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& error) {
    throw Error({path, {}, "metadata"},
                std::string("no readable expression_names: ") + error.what());
  }
  if (data.expression_names().size() != h.named_expression_count)
    throw Error({path, {}, "metadata"}, "lists " + std::to_string(data.expression_names().size()) +
                                            " expression names, the header " +
                                            std::to_string(h.named_expression_count));
  data.mean().resize(3 * h.vertex_count);
  r.floats(data.mean().data(), data.mean().size(), "mean");
  data.core().resize(core_floats(h));
  r.floats(data.core().data(), data.core().size(), "core");
  data.neutral_expression().resize(h.expression_modes);
  r.floats(data.neutral_expression().data(), h.expression_modes, "neutral_expression");
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> table(
      h.named_expression_count, h.expression_modes);
  r.floats(table.data(), table.size(), "named_expressions");
  data.named_expressions() = table;
  data.mean_identity().resize(h.identity_modes);
  r.floats(data.mean_identity().data(), h.identity_modes, "mean_identity");
  table.resize(h.training_identity_count, h.identity_modes);
  r.floats(table.data(), table.size(), "training_identities");
  data.training_identities() = table;
  const std::vector<int> triangles = r.ints(3ull * h.triangle_count, h.vertex_count, "triangles");
  data.triangles() = Eigen::Map<const Eigen::Matrix3Xi>(triangles.data(), 3, h.triangle_count);
  data.landmarks() = r.ints(h.landmark_count, h.vertex_count, "landmarks");
  data.contour_right() = r.ints(h.contour_right_count, h.vertex_count, "contour_right");
  data.contour_left() = r.ints(h.contour_left_count, h.vertex_count, "contour_left");
  // A valid checksum says the bytes are as written, not that the writer's numbers were.
  const auto finite = [&](bool ok, const char* section) {
    if (!ok) throw Error({path, {}, section}, "holds a NaN or infinite value");
  };
  finite(data.mean().allFinite(), "mean");
  finite(
      std::all_of(data.core().begin(), data.core().end(), [](float v) { return std::isfinite(v); }),
      "core");
  finite(data.neutral_expression().allFinite() && data.named_expressions().allFinite(),
         "named_expressions");
  finite(data.mean_identity().allFinite() && data.training_identities().allFinite(),
         "training_identities");
  return model;
}

}  // namespace mien
