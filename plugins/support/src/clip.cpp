#include "mien/ofx/clip.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

PropertySet define_clip(OfxImageEffectHandle descriptor, const char* name, bool optional,
                        const std::vector<std::string>& components) {
  OfxPropertySetHandle props = nullptr;
  check(image_effect_suite().clipDefine(descriptor, name, &props), "clipDefine");
  PropertySet p(props);
  p.set_strings(kOfxImageEffectPropSupportedComponents, components);
  if (optional) p.set_int(kOfxImageClipPropOptional, 1);
  return p;
}

Clip::Clip(OfxImageEffectHandle instance, const char* name) : name_(name) {
  OfxPropertySetHandle props = nullptr;
  check(image_effect_suite().clipGetHandle(instance, name, &handle_, &props), "clipGetHandle");
  props_ = PropertySet(props);
}

bool Clip::connected() const { return props_.get_int_or(kOfxImageClipPropConnected, 1) != 0; }

double Clip::pixel_aspect() const { return props_.get_double_or(kOfxImagePropPixelAspectRatio, 1.0); }

double Clip::frame_rate() const { return props_.get_double_or(kOfxImageEffectPropFrameRate, 0.0); }

Premultiplication Clip::premultiplication() const {
  return premultiplication_from(props_.get_string_or(kOfxImageEffectPropPreMultiplication, kOfxImageOpaque));
}

OfxRangeD Clip::frame_range() const {
  return {props_.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 0),
          props_.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 1)};
}

OfxRectD Clip::region_of_definition(double time) const {
  OfxRectD rod{0, 0, 0, 0};
  check(image_effect_suite().clipGetRegionOfDefinition(handle_, time, &rod), "clipGetRegionOfDefinition");
  return rod;
}

Image Clip::fetch(double time) const {
  OfxPropertySetHandle image = nullptr;
  const OfxStatus status = image_effect_suite().clipGetImage(handle_, time, nullptr, &image);
  if (status == kOfxStatFailed || (status == kOfxStatOK && !image)) return Image();
  check(status, "clipGetImage");
  return Image(image);
}

}  // namespace mien::ofx
