#include "mien/pixels/flow_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

constexpr const char* kSchema = "mien.flow/1";

int parse_int_attribute(const std::map<std::string, std::string>& attributes, const char* name,
                        const std::string& path) {
  const auto found = attributes.find(name);
  if (found == attributes.end()) throw Error({path, {}, name}, "missing (not a flow image of Mien's?)");
  char* end = nullptr;
  const long value = std::strtol(found->second.c_str(), &end, 10);
  if (found->second.empty() || *end != '\0' || value < -2147483647L || value > 2147483647L)
    throw Error({path, {}, name}, "'" + found->second + "' is not a frame number");
  return static_cast<int>(value);
}

// A source position: a frame number, or a point between two written with every digit
// (quarters and the like print exactly), e.g. "2390" or "2390.25".
double parse_position_attribute(const std::map<std::string, std::string>& attributes, const char* name,
                                const std::string& path) {
  const auto found = attributes.find(name);
  if (found == attributes.end()) throw Error({path, {}, name}, "missing (not a flow image of Mien's?)");
  char* end = nullptr;
  const double value = std::strtod(found->second.c_str(), &end);
  if (found->second.empty() || *end != '\0' || !std::isfinite(value) || std::abs(value) > 2147483647.0)
    throw Error({path, {}, name}, "'" + found->second + "' is not a source position");
  return value;
}

}  // namespace

Image make_flow_image(const ImageHeader& frame) {
  Image flow;
  flow.display_window = frame.display_window;
  flow.data_window = frame.display_window;
  flow.channels = {"R", "G", "B", "A"};
  flow.pixel_aspect = frame.pixel_aspect;
  flow.file_pixel_type = PixelType::float32;  // half would quantise 50 px to 1/32 px
  flow.pixels.assign(flow.value_count(), 0.0f);
  return flow;
}

double largest_face_displacement(const Image& flow) {
  double largest = 0;
  const size_t channels = flow.channels.size();
  for (size_t i = 0; channels >= 4 && i + 3 < flow.pixels.size(); i += channels)
    if (flow.pixels[i + 3] > 0)
      largest = std::max(largest, std::hypot(double{flow.pixels[i]}, double{flow.pixels[i + 1]}));
  return largest;
}

std::map<std::string, std::string> flow_provenance(uint32_t retime_checksum, int frame,
                                                   double source_position, bool leaves_alone) {
  char position[32];
  std::snprintf(position, sizeof position, "%.17g", source_position);
  return {{"mien:schema", kSchema},
          {"mien:retime_checksum", hex32(retime_checksum)},
          {"mien:frame", std::to_string(frame)},
          {"mien:source_frame", position},
          {"mien:leaves_alone", leaves_alone ? "1" : "0"}};
}

FlowProvenance read_flow_provenance(const std::map<std::string, std::string>& attributes,
                                    const std::string& path) {
  const auto schema = attributes.find("mien:schema");
  if (schema == attributes.end() || schema->second != kSchema)
    throw Error({path, {}, "mien:schema"},
                schema == attributes.end() ? "missing: not a flow image written by `mien flow`"
                                           : "'" + schema->second + "', this build reads " + kSchema);
  FlowProvenance provenance;
  const auto checksum = attributes.find("mien:retime_checksum");
  if (checksum == attributes.end()) throw Error({path, {}, "mien:retime_checksum"}, "missing");
  provenance.retime_checksum = parse_hex32(checksum->second, path, "mien:retime_checksum");
  provenance.frame = parse_int_attribute(attributes, "mien:frame", path);
  provenance.source_position = parse_position_attribute(attributes, "mien:source_frame", path);
  const auto alone = attributes.find("mien:leaves_alone");
  provenance.leaves_alone = alone != attributes.end() && alone->second == "1";
  return provenance;
}

void check_frame_matches_fit(const ImageHeader& frame, const FitSidecar& fit,
                             const std::string& path, int frame_number) {
  if (frame.display_window.width != fit.image_width || frame.display_window.height != fit.image_height)
    throw Error({path, frame_number, {}},
                "frame is " + std::to_string(frame.display_window.width) + "x" +
                    std::to_string(frame.display_window.height) + ", the fit was made on " +
                    std::to_string(fit.image_width) + "x" + std::to_string(fit.image_height));
}

}  // namespace mien
