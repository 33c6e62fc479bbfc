// What the C-API test plug-ins share (c_api_test_plugins.cpp, host_mapping_test_plugins.cpp):
// the suites, fetched at load, and small helpers over the OpenFX C API. No plugins/support
// code, so that the host is checked by code that does not share its assumptions. Each bundle
// that includes this has its own copy of the globals.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstring>

#include "ofxImageEffect.h"
#include "ofxMessage.h"
#include "ofxParam.h"
#include "ofxProperty.h"

namespace c_api_test {

inline OfxHost* g_host = nullptr;
inline const OfxPropertySuiteV1* g_props = nullptr;
inline const OfxImageEffectSuiteV1* g_effects = nullptr;
inline const OfxParameterSuiteV1* g_params = nullptr;
inline const OfxMessageSuiteV2* g_messages = nullptr;

inline void set_host(OfxHost* host) { g_host = host; }

inline OfxStatus load() {
  if (!g_host) return kOfxStatErrMissingHostFeature;
  g_props = static_cast<const OfxPropertySuiteV1*>(
      g_host->fetchSuite(g_host->host, kOfxPropertySuite, 1));
  g_effects = static_cast<const OfxImageEffectSuiteV1*>(
      g_host->fetchSuite(g_host->host, kOfxImageEffectSuite, 1));
  g_params = static_cast<const OfxParameterSuiteV1*>(
      g_host->fetchSuite(g_host->host, kOfxParameterSuite, 1));
  g_messages =
      static_cast<const OfxMessageSuiteV2*>(g_host->fetchSuite(g_host->host, kOfxMessageSuite, 2));
  return g_props && g_effects && g_params && g_messages ? kOfxStatOK
                                                        : kOfxStatErrMissingHostFeature;
}

// ---- small helpers over the C API ----

inline OfxPropertySetHandle effect_props(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = nullptr;
  g_effects->getPropertySet(effect, &props);
  return props;
}

inline OfxPropertySetHandle define_clip(OfxImageEffectHandle effect, const char* name) {
  OfxPropertySetHandle clip = nullptr;
  g_effects->clipDefine(effect, name, &clip);
  g_props->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  return clip;
}

inline void describe_common(OfxImageEffectHandle effect, const char* label, bool filter,
                            bool general) {
  OfxPropertySetHandle p = effect_props(effect);
  g_props->propSetString(p, kOfxPropLabel, 0, label);
  g_props->propSetString(p, kOfxImageEffectPluginPropGrouping, 0, "Mien/Test");
  int n = 0;
  if (filter)
    g_props->propSetString(p, kOfxImageEffectPropSupportedContexts, n++,
                           kOfxImageEffectContextFilter);
  if (general)
    g_props->propSetString(p, kOfxImageEffectPropSupportedContexts, n++,
                           kOfxImageEffectContextGeneral);
  g_props->propSetString(p, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  g_props->propSetString(p, kOfxImageEffectPluginRenderThreadSafety, 0,
                         kOfxImageEffectRenderFullySafe);
}

struct Image {
  OfxPropertySetHandle handle = nullptr;
  char* data = nullptr;
  OfxRectI bounds{0, 0, 0, 0};
  int row_bytes = 0;
  int components = 4;  // from the image's kOfxImageEffectPropComponents: 4, 3 or 1
  // Pixel (x, y) or nullptr outside the image.
  float* at(int x, int y) const {
    if (!handle || x < bounds.x1 || x >= bounds.x2 || y < bounds.y1 || y >= bounds.y2)
      return nullptr;
    return reinterpret_cast<float*>(data + static_cast<long>(y - bounds.y1) * row_bytes) +
           components * (x - bounds.x1);
  }
};

// An image of `clip_name` at `time`; handle stays null when the host has none.
inline Image fetch(OfxImageEffectHandle effect, const char* clip_name, double time) {
  Image image;
  OfxImageClipHandle clip = nullptr;
  if (g_effects->clipGetHandle(effect, clip_name, &clip, nullptr) != kOfxStatOK) return image;
  if (g_effects->clipGetImage(clip, time, nullptr, &image.handle) != kOfxStatOK) {
    image.handle = nullptr;
    return image;
  }
  void* data = nullptr;
  g_props->propGetPointer(image.handle, kOfxImagePropData, 0, &data);
  image.data = static_cast<char*>(data);
  g_props->propGetIntN(image.handle, kOfxImagePropBounds, 4, &image.bounds.x1);
  g_props->propGetInt(image.handle, kOfxImagePropRowBytes, 0, &image.row_bytes);
  char* components = nullptr;
  g_props->propGetString(image.handle, kOfxImageEffectPropComponents, 0, &components);
  if (components && !std::strcmp(components, kOfxImageComponentRGB)) image.components = 3;
  if (components && !std::strcmp(components, kOfxImageComponentAlpha)) image.components = 1;
  return image;
}

inline void release(Image& image) {
  if (image.handle) g_effects->clipReleaseImage(image.handle);
  image.handle = nullptr;
}

inline double param_double(OfxImageEffectHandle effect, const char* name, double time) {
  OfxParamSetHandle set = nullptr;
  OfxParamHandle param = nullptr;
  double value = 0;
  g_effects->getParamSet(effect, &set);
  g_params->paramGetHandle(set, name, &param, nullptr);
  g_params->paramGetValueAtTime(param, time, &value);
  return value;
}

inline int param_int(OfxImageEffectHandle effect, const char* name, double time) {
  OfxParamSetHandle set = nullptr;
  OfxParamHandle param = nullptr;
  int value = 0;
  g_effects->getParamSet(effect, &set);
  g_params->paramGetHandle(set, name, &param, nullptr);
  g_params->paramGetValueAtTime(param, time, &value);
  return value;
}

struct RenderArgs {
  double time = 0;
  OfxRectI window{0, 0, 0, 0};
  double scale[2] = {1, 1};
};

inline RenderArgs render_args(OfxPropertySetHandle in) {
  RenderArgs args;
  g_props->propGetDouble(in, kOfxPropTime, 0, &args.time);
  g_props->propGetIntN(in, kOfxImageEffectPropRenderWindow, 4, &args.window.x1);
  g_props->propGetDoubleN(in, kOfxImageEffectPropRenderScale, 2, args.scale);
  return args;
}

inline OfxStatus fail_with(OfxImageEffectHandle effect, const char* text) {
  g_messages->setPersistentMessage(effect, kOfxMessageError, "", "%s", text);
  return kOfxStatFailed;
}

// Applies `f` to every pixel of the render window: out = f(source pixel or nullptr).
template <typename F>
inline OfxStatus map_source(OfxImageEffectHandle effect, OfxPropertySetHandle in, F f) {
  const RenderArgs args = render_args(in);
  Image source = fetch(effect, kOfxImageEffectSimpleSourceClipName, args.time);
  Image output = fetch(effect, kOfxImageEffectOutputClipName, args.time);
  if (!output.handle) {
    release(source);
    return fail_with(effect, "no output image");
  }
  for (int y = args.window.y1; y < args.window.y2; ++y)
    for (int x = args.window.x1; x < args.window.x2; ++x)
      if (float* out = output.at(x, y)) f(source.at(x, y), out);
  release(source);
  release(output);
  return kOfxStatOK;
}

}  // namespace c_api_test
