// One image in memory and its file I/O through OpenImageIO (EXR, and on input any format
// OIIO reads). Pixels are float in memory whatever the file holds; the file's pixel type is
// kept so that a half-float EXR written back is bit-identical.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mien/image/frame_rate.hpp"

namespace mien {

// Pixel rectangle, y down from the top-left corner (OpenEXR's and OIIO's convention).
struct Rect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool operator==(const Rect& other) const {
    return x == other.x && y == other.y && width == other.width && height == other.height;
  }
};

// Whether the two rectangles share a pixel. A data window that shares none with its display
// window (all overscan) shows nothing of the frame.
inline bool overlaps(const Rect& a, const Rect& b) {
  return a.width > 0 && a.height > 0 && b.width > 0 && b.height > 0 && a.x < b.x + b.width &&
         b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

enum class PixelType { half, float32, uint8, uint16 };

struct Image {
  Rect data_window;                   // the pixels stored
  Rect display_window;                // the frame they belong to; may differ from the data window
  std::vector<std::string> channels;  // e.g. R, G, B, A
  float pixel_aspect = 1.0f;
  // The rate the sequence plays at, as the file states it (OpenEXR's standard rational
  // framesPerSecond, "FramesPerSecond" in newer OIIO); absent: the file states none. Written
  // back, as framesPerSecond, when set.
  std::optional<FrameRateRatio> frames_per_second;
  PixelType file_pixel_type = PixelType::float32;  // what the file held / what a write stores
  std::vector<float> pixels;  // interleaved channels, rows top to bottom over the data window
  // The file's string attributes whose names start with "mien:" (provenance of a stage's
  // output, e.g. which retime sidecar a flow frame was made from). Written as EXR strings.
  std::map<std::string, std::string> attributes;

  int channel_count() const { return static_cast<int>(channels.size()); }
  size_t value_count() const {
    return static_cast<size_t>(data_window.width) * data_window.height * channels.size();
  }
  // Value of channel c at pixel (x, y), in data-window-relative coordinates.
  float& at(int x, int y, int c) {
    return pixels[(static_cast<size_t>(y) * data_window.width + x) * channels.size() + c];
  }
  float at(int x, int y, int c) const {
    return pixels[(static_cast<size_t>(y) * data_window.width + x) * channels.size() + c];
  }
};

// What a file's header says, without its pixels.
struct ImageHeader {
  Rect data_window;
  Rect display_window;
  std::vector<std::string> channels;
  PixelType pixel_type = PixelType::float32;
  float pixel_aspect = 1.0f;
  std::optional<FrameRateRatio> frames_per_second;  // as Image::frames_per_second
  std::string format;  // OIIO's format name: "openexr", "png", ...
  std::map<std::string, std::string> attributes;  // as Image::attributes
  // Same frame layout: windows, channels, pixel type and aspect (the format may differ).
  bool same_layout(const ImageHeader& other) const {
    return data_window == other.data_window && display_window == other.display_window &&
           channels == other.channels && pixel_type == other.pixel_type &&
           pixel_aspect == other.pixel_aspect;
  }
};

// Reads the header of the first subimage only. Throws mien::Error naming the file.
ImageHeader read_image_header(const std::string& path);

// The most channel values an image read may hold: 2^30, 4 GiB as float (a 16384 × 16384
// RGBA frame; an 8K RGBA frame is an eighth of it). Bounds what a file's header can make
// read_image allocate.
constexpr uint64_t kMaxImageValues = uint64_t{1} << 30;

// Reads the first subimage. Throws mien::Error naming the file when it cannot be opened,
// is not an image, is truncated, or its data window holds more than kMaxImageValues values.
Image read_image(const std::string& path);

// Writes atomically: to a temporary file in the same folder, then renamed over `path`, so
// an interrupted or failed write never leaves a partial file and never damages an existing
// one. EXR output uses ZIP compression.
void write_image(const std::string& path, const Image& image);

// "half", "float", "uint8", "uint16".
const char* pixel_type_name(PixelType type);

}  // namespace mien
