// A clip of an effect instance: what it says about itself and its images.
#pragma once

#include <string>
#include <vector>

#include "mien/ofx/image.hpp"
#include "mien/ofx/property_set.hpp"
#include "ofxImageEffect.h"

namespace mien::ofx {

// In describe-in-context: defines clip `name` taking `components` (RGBA unless told).
PropertySet define_clip(OfxImageEffectHandle descriptor, const char* name, bool optional = false,
                        const std::vector<std::string>& components = {kOfxImageComponentRGBA});

class Clip {
 public:
  Clip(OfxImageEffectHandle instance, const char* name);

  const std::string& name() const { return name_; }
  bool connected() const;
  double pixel_aspect() const;
  // Frames per second (kOfxImageEffectPropFrameRate: for an input clip, the clip's rate);
  // 0 when the host does not say.
  double frame_rate() const;
  Premultiplication premultiplication() const;
  OfxRangeD frame_range() const;
  // Canonical coordinates.
  OfxRectD region_of_definition(double time) const;
  // An empty Image when the host has none at that time (the specification's "treat as
  // transparent black"); throws StatusError for other failures.
  Image fetch(double time) const;

 private:
  std::string name_;
  OfxImageClipHandle handle_ = nullptr;
  PropertySet props_;
};

}  // namespace mien::ofx
