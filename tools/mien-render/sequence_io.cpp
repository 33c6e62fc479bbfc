#include "sequence_io.hpp"

#include <cmath>

#include "ofxImageEffect.h"

namespace mien::render {

namespace {

int channel_index(const std::vector<std::string>& channels, const char* name) {
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == name) return static_cast<int>(i);
  return -1;
}

// Display window of the project at 1 / factor of its size.
Rect scaled_display(const ProjectFormat& project, int factor) {
  const Rect& d = project.display;
  return {static_cast<int>(std::floor(static_cast<double>(d.x) / factor)),
          static_cast<int>(std::floor(static_cast<double>(d.y) / factor)),
          static_cast<int>(std::ceil(static_cast<double>(d.width) / factor)),
          static_cast<int>(std::ceil(static_cast<double>(d.height) / factor))};
}

}  // namespace

std::shared_ptr<HostImage> read_frame(const std::string& path, const std::string& unique_id,
                                      ImageHeader* header) {
  const Image file = read_image(path);
  if (header) {
    header->display_window = file.display_window;
    header->data_window = file.data_window;
    header->channels = file.channels;
    header->pixel_aspect = file.pixel_aspect;
  }
  const Rect& dw = file.data_window;
  const Rect& disp = file.display_window;
  auto image = std::make_shared<HostImage>();
  // x from the display window's left edge; y up from its bottom row.
  image->bounds.x1 = dw.x - disp.x;
  image->bounds.x2 = image->bounds.x1 + dw.width;
  image->bounds.y1 = (disp.y + disp.height) - (dw.y + dw.height);
  image->bounds.y2 = image->bounds.y1 + dw.height;
  image->pixel_aspect = file.pixel_aspect;
  image->unique_id = unique_id;
  const int r = channel_index(file.channels, "R"), g = channel_index(file.channels, "G"),
            b = channel_index(file.channels, "B"), a = channel_index(file.channels, "A");
  image->premultiplication = a >= 0 ? kOfxImagePreMultiplied : kOfxImageOpaque;
  const size_t pixels = static_cast<size_t>(dw.width) * dw.height;
  image->storage.resize(pixels * 4 + 4);
  const int channels = file.channel_count();
  for (size_t i = 0; i < pixels; ++i) {
    const float* in = file.pixels.data() + i * channels;
    float* out = image->storage.data() + i * 4;
    out[0] = r >= 0 ? in[r] : 0.0f;
    out[1] = g >= 0 ? in[g] : 0.0f;
    out[2] = b >= 0 ? in[b] : 0.0f;
    out[3] = a >= 0 ? in[a] : 1.0f;
  }
  // The file's last row is the image's bottom row: point there and step up backwards.
  const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(dw.width) * 4 * sizeof(float);
  image->data = image->storage.data() + (dw.height > 0 ? (dw.height - 1) * dw.width * 4 : 0);
  image->row_bytes = -row_bytes;
  return image;
}

OfxRectD canonical_region(const ImageHeader& header) {
  const Rect& dw = header.data_window;
  const Rect& disp = header.display_window;
  const double par = header.pixel_aspect;
  const double x1 = dw.x - disp.x;
  const double y1 = (disp.y + disp.height) - (dw.y + dw.height);
  return {x1 * par, y1, (x1 + dw.width) * par, y1 + dw.height};
}

OfxRectI pixel_bounds(const OfxRectD& rod, double scale, double pixel_aspect) {
  // A small tolerance so that 0.5 * 1919.9999999 is not taken for a whole extra pixel.
  auto lo = [](double v) { return static_cast<int>(std::floor(v + 1e-9)); };
  auto hi = [](double v) { return static_cast<int>(std::ceil(v - 1e-9)); };
  return {lo(rod.x1 * scale / pixel_aspect), lo(rod.y1 * scale), hi(rod.x2 * scale / pixel_aspect),
          hi(rod.y2 * scale)};
}

Image file_image(const HostImage& image, const ProjectFormat& project, int factor,
                 PixelType pixel_type, bool alpha) {
  const Rect display = scaled_display(project, factor);
  Image file;
  file.display_window = display;
  file.channels = {"R", "G", "B", "A"};
  if (!alpha) file.channels.pop_back();
  const int channels = alpha ? 4 : 3;
  file.pixel_aspect = project.pixel_aspect;
  file.file_pixel_type = pixel_type;
  const OfxRectI& b = image.bounds;
  file.data_window.x = display.x + b.x1;
  file.data_window.width = b.x2 - b.x1;
  file.data_window.height = b.y2 - b.y1;
  file.data_window.y = (display.y + display.height) - b.y2;
  file.pixels.resize(file.value_count());
  for (int row = 0; row < file.data_window.height; ++row) {
    const int y = b.y2 - 1 - row;  // file rows run top down
    const float* in = image.pixel(b.x1, y);
    float* out = file.pixels.data() + static_cast<size_t>(row) * file.data_window.width * channels;
    for (int x = 0; x < file.data_window.width; ++x, in += 4, out += channels)
      std::copy(in, in + channels, out);
  }
  return file;
}

bool is_other_channel(const std::string& name) {
  return name != "R" && name != "G" && name != "B" && name != "A";
}

void add_other_channels(Image& out, const Image& plate) {
  std::vector<int> others;
  for (int c = 0; c < plate.channel_count(); ++c)
    if (is_other_channel(plate.channels[c])) others.push_back(c);
  if (others.empty()) return;
  const int before = out.channel_count(), after = before + static_cast<int>(others.size());
  const Rect& w = out.data_window;
  const Rect& p = plate.data_window;
  std::vector<float> pixels(static_cast<size_t>(w.width) * w.height * after, 0.0f);
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      const float* from = out.pixels.data() + (static_cast<size_t>(y) * w.width + x) * before;
      float* to = pixels.data() + (static_cast<size_t>(y) * w.width + x) * after;
      std::copy(from, from + before, to);
      const int px = w.x + x - p.x, py = w.y + y - p.y;  // in the plate's data window
      if (px < 0 || py < 0 || px >= p.width || py >= p.height) continue;
      const float* in =
          plate.pixels.data() + (static_cast<size_t>(py) * p.width + px) * plate.channel_count();
      for (size_t k = 0; k < others.size(); ++k) to[before + k] = in[others[k]];
    }
  for (const int c : others) out.channels.push_back(plate.channels[c]);
  out.pixels = std::move(pixels);
}

}  // namespace mien::render
