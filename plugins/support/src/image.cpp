#include "mien/ofx/image.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

BitDepth bit_depth_from(const std::string& ofx) {
  if (ofx == kOfxBitDepthByte) return BitDepth::byte;
  if (ofx == kOfxBitDepthShort) return BitDepth::short_int;
  if (ofx == kOfxBitDepthHalf) return BitDepth::half;
  if (ofx == kOfxBitDepthFloat) return BitDepth::real;
  return BitDepth::none;
}

Premultiplication premultiplication_from(const std::string& ofx) {
  if (ofx == kOfxImagePreMultiplied) return Premultiplication::premultiplied;
  if (ofx == kOfxImageUnPreMultiplied) return Premultiplication::unpremultiplied;
  return Premultiplication::opaque;
}

const char* to_ofx(Premultiplication premultiplication) {
  switch (premultiplication) {
    case Premultiplication::premultiplied: return kOfxImagePreMultiplied;
    case Premultiplication::unpremultiplied: return kOfxImageUnPreMultiplied;
    case Premultiplication::opaque: break;
  }
  return kOfxImageOpaque;
}

int component_count(const std::string& c) {
  if (c == kOfxImageComponentRGBA) return 4;
  if (c == kOfxImageComponentRGB) return 3;
  if (c == kOfxImageComponentAlpha) return 1;
  return 0;
}

Image::Image(OfxPropertySetHandle handle) : handle_(handle) {
  const PropertySet p(handle);
  view_.data = p.get_pointer(kOfxImagePropData);
  const auto b = p.get_ints(kOfxImagePropBounds, 4);
  view_.bounds = {b[0], b[1], b[2], b[3]};
  view_.row_bytes = p.get_int(kOfxImagePropRowBytes);
  view_.components = component_count(p.get_string(kOfxImageEffectPropComponents));
  view_.depth = bit_depth_from(p.get_string(kOfxImageEffectPropPixelDepth));
  view_.premultiplication =
      premultiplication_from(p.get_string_or(kOfxImageEffectPropPreMultiplication, kOfxImageOpaque));
  view_.pixel_aspect = p.get_double_or(kOfxImagePropPixelAspectRatio, 1.0);
  view_.render_scale = {p.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 0),
                        p.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 1)};
}

Image::~Image() { release(); }

Image::Image(Image&& other) noexcept : handle_(other.handle_), view_(other.view_) {
  other.handle_ = nullptr;
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    release();
    handle_ = other.handle_;
    view_ = other.view_;
    other.handle_ = nullptr;
  }
  return *this;
}

std::string Image::unique_id() const {
  return PropertySet(handle_).get_string_or(kOfxImagePropUniqueIdentifier, "");
}

void Image::release() noexcept {
  if (handle_ && suites().image_effect) suites().image_effect->clipReleaseImage(handle_);
  handle_ = nullptr;
}

}  // namespace mien::ofx
