// Test plug-ins that declare what openfx-misc's filters declare, so that the host's handling
// of it is tested without third-party code. One bundle, four effects:
//   org.mien.test.MaskedInvert  filter and general: Source and an optional Alpha-only Mask
//                               clip (as Invert, Clamp, Gamma declare): out = (1 - m) S +
//                               m (1 - S) in R, G, B, alpha kept; m the mask's A, 1 with no
//                               Mask connected
//   org.mien.test.TimeOffset    filter, temporal access: Source at t - offset, as an identity
//                               (as openfx-misc's TimeOffset answers)
//   org.mien.test.Shift         filter: Source moved by (dx, dy) canonical pixels, its region
//                               of definition with it (a Transform's translation); with
//                               `region_fault` 1-5 the region is NaN, 60000 x 60000, 1e9
//                               wide, inverted or 1.5e9 away (what a broken plug-in states)
//   org.mien.test.Matte         filter: Source taken as RGB only, Output given as Alpha only:
//                               A = R + G
// Each fails with a persistent message when the host hands it images in other components
// than the clip settled on.
#include "c_api_test_support.hpp"

namespace {

using namespace c_api_test;

OfxPropertySetHandle define_clip_taking(OfxImageEffectHandle effect, const char* name,
                                        const char* components) {
  OfxPropertySetHandle clip = nullptr;
  g_effects->clipDefine(effect, name, &clip);
  g_props->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, components);
  return clip;
}

OfxPropertySetHandle define_int_param(OfxImageEffectHandle effect, const char* name) {
  OfxParamSetHandle set = nullptr;
  OfxPropertySetHandle props = nullptr;
  g_effects->getParamSet(effect, &set);
  g_params->paramDefine(set, kOfxParamTypeInteger, name, &props);
  return props;
}

bool clip_connected(OfxImageEffectHandle effect, const char* name) {
  OfxImageClipHandle clip = nullptr;
  OfxPropertySetHandle props = nullptr;
  int connected = 0;
  if (g_effects->clipGetHandle(effect, name, &clip, &props) != kOfxStatOK) return false;
  g_props->propGetInt(props, kOfxImageClipPropConnected, 0, &connected);
  return connected != 0;
}

// ---- MaskedInvert ----

OfxStatus masked_invert_main(const char* action, const void* handle, OfxPropertySetHandle in,
                             OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Masked invert (C API test)", true, true);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    OfxPropertySetHandle mask = define_clip_taking(effect, "Mask", kOfxImageComponentAlpha);
    g_props->propSetInt(mask, kOfxImageClipPropOptional, 0, 1);
    g_props->propSetInt(mask, kOfxImageClipPropIsMask, 0, 1);
    define_clip(effect, kOfxImageEffectOutputClipName);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    const bool masked = clip_connected(effect, "Mask");
    Image mask = masked ? fetch(effect, "Mask", args.time) : Image{};
    if (masked && (!mask.handle || mask.components != 1)) {
      release(mask);
      return fail_with(effect, "the Mask clip is not an Alpha image");
    }
    Image source = fetch(effect, kOfxImageEffectSimpleSourceClipName, args.time);
    Image output = fetch(effect, kOfxImageEffectOutputClipName, args.time);
    for (int y = args.window.y1; y < args.window.y2; ++y)
      for (int x = args.window.x1; x < args.window.x2; ++x) {
        float* o = output.at(x, y);
        const float* s = source.at(x, y);
        if (!o || !s) continue;
        const float* a = mask.at(x, y);
        const float m = masked ? (a ? a[0] : 0.0f) : 1.0f;
        for (int c = 0; c < 3; ++c) o[c] = (1.0f - m) * s[c] + m * (1.0f - s[c]);
        o[3] = s[3];
      }
    const bool rendered = output.handle != nullptr;
    release(source);
    release(output);
    release(mask);
    return rendered ? kOfxStatOK : fail_with(effect, "no output image");
  }
  return kOfxStatReplyDefault;
}

// ---- TimeOffset ----

OfxStatus time_offset_main(const char* action, const void* handle, OfxPropertySetHandle in,
                           OfxPropertySetHandle out) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Time offset (C API test)", true, false);
    g_props->propSetInt(effect_props(effect), kOfxImageEffectPropTemporalClipAccess, 0, 1);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    OfxPropertySetHandle source = define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    g_props->propSetInt(source, kOfxImageEffectPropTemporalClipAccess, 0, 1);
    define_clip(effect, kOfxImageEffectOutputClipName);
    define_int_param(effect, "offset");
    return kOfxStatOK;
  }
  double time = 0;
  if (in) g_props->propGetDouble(in, kOfxPropTime, 0, &time);
  const double from = time - param_int(effect, "offset", time);
  if (!std::strcmp(action, kOfxImageEffectActionGetFramesNeeded)) {
    const double range[2] = {from, from};
    g_props->propSetDoubleN(out, "OfxImageClipPropFrameRange_Source", 2, range);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionIsIdentity)) {
    g_props->propSetString(out, kOfxPropName, 0, kOfxImageEffectSimpleSourceClipName);
    g_props->propSetDouble(out, kOfxPropTime, 0, from);
    return kOfxStatOK;
  }
  // Source's region at t - offset, not the default (Source's at t): a frame missing at t
  // must not fail the frame that shows t - offset.
  if (!std::strcmp(action, kOfxImageEffectActionGetRegionOfDefinition)) {
    OfxImageClipHandle source = nullptr;
    OfxRectD rod{0, 0, 0, 0};
    g_effects->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &source, nullptr);
    if (g_effects->clipGetRegionOfDefinition(source, from, &rod) != kOfxStatOK)
      return fail_with(effect, "no region of definition for Source");
    g_props->propSetDoubleN(out, kOfxImageEffectPropRegionOfDefinition, 4, &rod.x1);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender))
    return fail_with(effect, "rendered, though it is an identity at every frame");
  return kOfxStatReplyDefault;
}

// ---- Shift ----

OfxStatus shift_main(const char* action, const void* handle, OfxPropertySetHandle in,
                     OfxPropertySetHandle out) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Shift (C API test)", true, false);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    define_clip(effect, kOfxImageEffectOutputClipName);
    define_int_param(effect, "dx");
    define_int_param(effect, "dy");
    define_int_param(effect, "region_fault");
    return kOfxStatOK;
  }
  double time = 0;
  if (in) g_props->propGetDouble(in, kOfxPropTime, 0, &time);
  const int dx = param_int(effect, "dx", time), dy = param_int(effect, "dy", time);
  if (!std::strcmp(action, kOfxImageEffectActionGetRegionOfDefinition)) {
    OfxImageClipHandle source = nullptr;
    OfxRectD rod{0, 0, 0, 0};
    g_effects->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &source, nullptr);
    if (g_effects->clipGetRegionOfDefinition(source, time, &rod) != kOfxStatOK)
      return fail_with(effect, "no region of definition for Source");
    double shifted[4] = {rod.x1 + dx, rod.y1 + dy, rod.x2 + dx, rod.y2 + dy};
    switch (param_int(effect, "region_fault", time)) {
      case 1:
        shifted[2] = std::nan("");
        break;
      case 2:
        shifted[2] = shifted[0] + 60000, shifted[3] = shifted[1] + 60000;
        break;
      case 3:
        shifted[2] += 1e9;
        break;
      case 4:
        std::swap(shifted[0], shifted[2]);
        break;
      case 5:
        shifted[0] += 1.5e9, shifted[2] += 1.5e9;
        break;
      default:
        break;
    }
    g_props->propSetDoubleN(out, kOfxImageEffectPropRegionOfDefinition, 4, shifted);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionGetRegionsOfInterest)) {
    double roi[4] = {0, 0, 0, 0};
    g_props->propGetDoubleN(in, kOfxImageEffectPropRegionOfInterest, 4, roi);
    const double source[4] = {roi[0] - dx, roi[1] - dy, roi[2] - dx, roi[3] - dy};
    g_props->propSetDoubleN(out, "OfxImageClipPropRoI_Source", 4, source);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    const double px = dx * args.scale[0], py = dy * args.scale[1];
    if (px != std::floor(px) || py != std::floor(py))
      return fail_with(effect, "the shift is not a whole number of pixels at this render scale");
    Image source = fetch(effect, kOfxImageEffectSimpleSourceClipName, args.time);
    Image output = fetch(effect, kOfxImageEffectOutputClipName, args.time);
    for (int y = args.window.y1; y < args.window.y2; ++y)
      for (int x = args.window.x1; x < args.window.x2; ++x) {
        float* o = output.at(x, y);
        const float* s = source.at(x - static_cast<int>(px), y - static_cast<int>(py));
        if (o)
          for (int c = 0; c < 4; ++c) o[c] = s ? s[c] : 0.0f;
      }
    const bool rendered = output.handle != nullptr;
    release(source);
    release(output);
    return rendered ? kOfxStatOK : fail_with(effect, "no output image");
  }
  return kOfxStatReplyDefault;
}

// ---- Matte ----

OfxStatus matte_main(const char* action, const void* handle, OfxPropertySetHandle in,
                     OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Matte (C API test)", true, false);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip_taking(effect, kOfxImageEffectSimpleSourceClipName, kOfxImageComponentRGB);
    define_clip_taking(effect, kOfxImageEffectOutputClipName, kOfxImageComponentAlpha);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    Image source = fetch(effect, kOfxImageEffectSimpleSourceClipName, args.time);
    Image output = fetch(effect, kOfxImageEffectOutputClipName, args.time);
    const bool right =
        source.handle && output.handle && source.components == 3 && output.components == 1;
    if (right)
      for (int y = args.window.y1; y < args.window.y2; ++y)
        for (int x = args.window.x1; x < args.window.x2; ++x) {
          float* o = output.at(x, y);
          const float* s = source.at(x, y);
          if (o) o[0] = s ? s[0] + s[1] : 0.0f;
        }
    release(source);
    release(output);
    return right ? kOfxStatOK : fail_with(effect, "images not in RGB (Source) and Alpha (Output)");
  }
  return kOfxStatReplyDefault;
}

OfxPlugin g_plugins[] = {
    {kOfxImageEffectPluginApi, 1, "org.mien.test.MaskedInvert", 1, 0, set_host, masked_invert_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.TimeOffset", 1, 0, set_host, time_offset_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.Shift", 1, 0, set_host, shift_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.Matte", 1, 0, set_host, matte_main},
};

}  // namespace

extern "C" {
__attribute__((visibility("default"))) int OfxGetNumberOfPlugins(void) {
  return sizeof(g_plugins) / sizeof(g_plugins[0]);
}
__attribute__((visibility("default"))) OfxPlugin* OfxGetPlugin(int nth) {
  return nth >= 0 && nth < OfxGetNumberOfPlugins() ? &g_plugins[nth] : nullptr;
}
}
