#include "host_image.hpp"

#include <algorithm>

#include "ofxImageEffect.h"

namespace mien::render {

std::shared_ptr<HostImage> make_image(const OfxRectI& bounds, int components) {
  auto image = std::make_shared<HostImage>();
  image->bounds = bounds;
  image->components = components;
  const int width = std::max(0, bounds.x2 - bounds.x1);
  const int height = std::max(0, bounds.y2 - bounds.y1);
  image->storage.assign(static_cast<size_t>(width) * height * components + 4, 0.0f);
  image->data = image->storage.data();
  image->row_bytes = static_cast<std::ptrdiff_t>(width) * components * sizeof(float);
  return image;
}

namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int ceil_div(int a, int b) { return -floor_div(-a, b); }

// A new image of `components` over `image`'s bounds, with its other attributes.
std::shared_ptr<HostImage> image_like(const HostImage& image, int components) {
  auto out = make_image(image.bounds, components);
  out->pixel_aspect = image.pixel_aspect;
  out->render_scale = image.render_scale;
  out->premultiplication = image.premultiplication;
  out->unique_id = image.unique_id;
  return out;
}

}  // namespace

// Output pixel (i, j) averages the source pixels [i f, (i+1) f) x [j f, (j+1) f) that the
// source holds, so images whose origin is a multiple of the factor scale exactly like a
// whole frame would.
std::shared_ptr<HostImage> downscale(const HostImage& image, int factor) {
  const OfxRectI& b = image.bounds;
  const int n = image.components;
  OfxRectI out_bounds{floor_div(b.x1, factor), floor_div(b.y1, factor), ceil_div(b.x2, factor),
                      ceil_div(b.y2, factor)};
  auto out = make_image(out_bounds, n);
  out->pixel_aspect = image.pixel_aspect;
  out->render_scale = image.render_scale / factor;
  out->premultiplication = image.premultiplication;
  for (int j = out_bounds.y1; j < out_bounds.y2; ++j) {
    for (int i = out_bounds.x1; i < out_bounds.x2; ++i) {
      double sum[4] = {0, 0, 0, 0};
      int count = 0;
      for (int y = std::max(j * factor, b.y1); y < std::min((j + 1) * factor, b.y2); ++y)
        for (int x = std::max(i * factor, b.x1); x < std::min((i + 1) * factor, b.x2); ++x) {
          const float* p = image.pixel(x, y);
          for (int c = 0; c < n; ++c) sum[c] += p[c];
          ++count;
        }
      float* q = out->pixel(i, j);
      for (int c = 0; c < n; ++c) q[c] = count ? static_cast<float>(sum[c] / count) : 0.0f;
    }
  }
  return out;
}

int component_count(const std::string& components) {
  if (components == kOfxImageComponentRGBA) return 4;
  if (components == kOfxImageComponentRGB) return 3;
  if (components == kOfxImageComponentAlpha) return 1;
  return 0;
}

const char* component_name(int count) {
  switch (count) {
    case 4:
      return kOfxImageComponentRGBA;
    case 3:
      return kOfxImageComponentRGB;
    case 1:
      return kOfxImageComponentAlpha;
    default:
      return kOfxImageComponentNone;
  }
}

std::string closest_components(const std::vector<std::string>& supported) {
  for (const char* choice :
       {kOfxImageComponentRGBA, kOfxImageComponentRGB, kOfxImageComponentAlpha})
    if (std::find(supported.begin(), supported.end(), choice) != supported.end()) return choice;
  return "";
}

std::shared_ptr<HostImage> map_components(const std::shared_ptr<HostImage>& rgba, int components) {
  if (!rgba || components == 4) return rgba;
  auto out = image_like(*rgba, components);
  const int first = components == 1 ? 3 : 0;  // Alpha keeps A; RGB keeps R, G, B
  if (components == 3) out->premultiplication = kOfxImageOpaque;
  out->unique_id += components == 1 ? "/alpha" : "/rgb";
  for (int y = rgba->bounds.y1; y < rgba->bounds.y2; ++y) {
    const float* in = rgba->pixel(rgba->bounds.x1, y);
    float* to = out->pixel(out->bounds.x1, y);
    for (int x = 0; x < rgba->width(); ++x, in += 4, to += components)
      std::copy_n(in + first, components, to);
  }
  return out;
}

std::shared_ptr<HostImage> to_rgba(const std::shared_ptr<HostImage>& image) {
  if (!image || image->components == 4) return image;
  auto out = image_like(*image, 4);
  const int n = image->components;
  for (int y = image->bounds.y1; y < image->bounds.y2; ++y) {
    const float* in = image->pixel(image->bounds.x1, y);
    float* to = out->pixel(out->bounds.x1, y);
    for (int x = 0; x < image->width(); ++x, in += n, to += 4) {
      if (n == 1) {
        to[0] = to[1] = to[2] = 0.0f;
        to[3] = in[0];
      } else {
        std::copy_n(in, 3, to);
        to[3] = 1.0f;
      }
    }
  }
  return out;
}

}  // namespace mien::render
