// Test plug-ins written straight against the OpenFX C API, sharing nothing with
// plugins/support/, so that the host is checked by code that does not share its
// assumptions. One bundle, four effects:
//   org.mien.test.Invert         filter: RGB -> 1 - RGB, alpha kept
//   org.mien.test.TemporalMix    general, clips A and B: (1 - mix) A(t) + mix B(t - 1),
//                                B(t) where B has no frame t - 1 (temporal access)
//   org.mien.test.Fail           filter: copies Source, fails with a persistent message at
//                                the frame given by its "fail_frame" parameter
//   org.mien.test.FullScaleOnly  filter: 2 x Source; says it does not support multiple
//                                resolutions and fails if rendered at a render scale; asks
//                                for sequential rendering
//   org.mien.test.Params         filter: fills the output with a colour made of one
//                                parameter of each type (RGBA, 2D double, 3D integer,
//                                boolean, choice, string), to check the variadic get calls
#include "c_api_test_support.hpp"

namespace {

using namespace c_api_test;

// ---- Invert ----

OfxStatus invert_main(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Invert (C API test)", true, true);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    define_clip(effect, kOfxImageEffectOutputClipName);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender))
    return map_source(effect, in, [](const float* s, float* o) {
      for (int c = 0; c < 3; ++c) o[c] = s ? 1.0f - s[c] : 1.0f;
      o[3] = s ? s[3] : 0.0f;
    });
  return kOfxStatReplyDefault;
}

// ---- TemporalMix ----

OfxStatus temporal_main(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle out) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Temporal mix (C API test)", false, true);
    g_props->propSetInt(effect_props(effect), kOfxImageEffectPropTemporalClipAccess, 0, 1);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, "A");
    OfxPropertySetHandle b = define_clip(effect, "B");
    g_props->propSetInt(b, kOfxImageEffectPropTemporalClipAccess, 0, 1);
    define_clip(effect, kOfxImageEffectOutputClipName);
    OfxParamSetHandle set = nullptr;
    OfxPropertySetHandle mix = nullptr;
    g_effects->getParamSet(effect, &set);
    g_params->paramDefine(set, kOfxParamTypeDouble, "mix", &mix);
    g_props->propSetDouble(mix, kOfxParamPropDefault, 0, 0.5);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionGetFramesNeeded)) {
    double time = 0;
    g_props->propGetDouble(in, kOfxPropTime, 0, &time);
    const double a[2] = {time, time};
    const double b[2] = {time - 1, time};
    g_props->propSetDoubleN(out, "OfxImageClipPropFrameRange_A", 2, a);
    g_props->propSetDoubleN(out, "OfxImageClipPropFrameRange_B", 2, b);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    const float mix = static_cast<float>(param_double(effect, "mix", args.time));
    Image a = fetch(effect, "A", args.time);
    Image b = fetch(effect, "B", args.time - 1);
    if (!b.handle) b = fetch(effect, "B", args.time);
    Image output = fetch(effect, kOfxImageEffectOutputClipName, args.time);
    if (!output.handle || !a.handle || !b.handle) {
      release(a);
      release(b);
      release(output);
      return fail_with(effect, "an input image is missing");
    }
    for (int y = args.window.y1; y < args.window.y2; ++y)
      for (int x = args.window.x1; x < args.window.x2; ++x) {
        float* o = output.at(x, y);
        const float* pa = a.at(x, y);
        const float* pb = b.at(x, y);
        if (!o) continue;
        for (int c = 0; c < 4; ++c) o[c] = (1.0f - mix) * (pa ? pa[c] : 0.0f) + mix * (pb ? pb[c] : 0.0f);
      }
    release(a);
    release(b);
    release(output);
    return kOfxStatOK;
  }
  return kOfxStatReplyDefault;
}

// ---- Fail ----

OfxStatus fail_main(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Fail (C API test)", true, false);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    define_clip(effect, kOfxImageEffectOutputClipName);
    OfxParamSetHandle set = nullptr;
    OfxPropertySetHandle frame = nullptr;
    g_effects->getParamSet(effect, &set);
    g_params->paramDefine(set, kOfxParamTypeInteger, "fail_frame", &frame);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    const int frame = param_int(effect, "fail_frame", args.time);
    if (static_cast<int>(args.time) == frame) {
      char text[64];
      std::snprintf(text, sizeof text, "deliberate failure at frame %d", frame);
      return fail_with(effect, text);
    }
    return map_source(effect, in, [](const float* s, float* o) {
      for (int c = 0; c < 4; ++c) o[c] = s ? s[c] : 0.0f;
    });
  }
  return kOfxStatReplyDefault;
}

// ---- FullScaleOnly ----

OfxStatus full_scale_main(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Full scale only (C API test)", true, false);
    g_props->propSetInt(effect_props(effect), kOfxImageEffectPropSupportsMultiResolution, 0, 0);
    g_props->propSetInt(effect_props(effect), kOfxImageEffectInstancePropSequentialRender, 0, 1);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    define_clip(effect, kOfxImageEffectOutputClipName);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    if (args.scale[0] != 1.0 || args.scale[1] != 1.0) return fail_with(effect, "rendered at a render scale");
    return map_source(effect, in, [](const float* s, float* o) {
      for (int c = 0; c < 4; ++c) o[c] = s ? 2.0f * s[c] : 0.0f;
    });
  }
  return kOfxStatReplyDefault;
}

// ---- Params ----

OfxParamHandle param_handle(OfxImageEffectHandle effect, const char* name) {
  OfxParamSetHandle set = nullptr;
  OfxParamHandle param = nullptr;
  g_effects->getParamSet(effect, &set);
  g_params->paramGetHandle(set, name, &param, nullptr);
  return param;
}

OfxPropertySetHandle define_param(OfxImageEffectHandle effect, const char* type, const char* name) {
  OfxParamSetHandle set = nullptr;
  OfxPropertySetHandle props = nullptr;
  g_effects->getParamSet(effect, &set);
  g_params->paramDefine(set, type, name, &props);
  return props;
}

OfxStatus params_main(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle) {
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (!std::strcmp(action, kOfxActionLoad)) return load();
  if (!std::strcmp(action, kOfxActionDescribe)) {
    describe_common(effect, "Params (C API test)", true, false);
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionDescribeInContext)) {
    define_clip(effect, kOfxImageEffectSimpleSourceClipName);
    define_clip(effect, kOfxImageEffectOutputClipName);
    define_param(effect, kOfxParamTypePage, "main");
    define_param(effect, kOfxParamTypeGroup, "advanced");
    const double colour[4] = {0.1, 0.2, 0.3, 0.4};
    g_props->propSetDoubleN(define_param(effect, kOfxParamTypeRGBA, "colour"), kOfxParamPropDefault, 4, colour);
    define_param(effect, kOfxParamTypeDouble2D, "offset");
    OfxPropertySetHandle counts = define_param(effect, kOfxParamTypeInteger3D, "counts");
    g_props->propSetString(counts, kOfxParamPropParent, 0, "advanced");
    define_param(effect, kOfxParamTypeBoolean, "flag");
    OfxPropertySetHandle mode = define_param(effect, kOfxParamTypeChoice, "mode");
    g_props->propSetString(mode, kOfxParamPropChoiceOption, 0, "zero");
    g_props->propSetString(mode, kOfxParamPropChoiceOption, 1, "one");
    g_props->propSetString(mode, kOfxParamPropChoiceOption, 2, "two");
    define_param(effect, kOfxParamTypeString, "label");
    OfxPropertySetHandle file = define_param(effect, kOfxParamTypeString, "file");
    g_props->propSetString(file, kOfxParamPropStringMode, 0, kOfxParamStringIsFilePath);
    define_param(effect, kOfxParamTypePushButton, "reset");
    return kOfxStatOK;
  }
  if (!std::strcmp(action, kOfxImageEffectActionRender)) {
    const RenderArgs args = render_args(in);
    double colour[4] = {0, 0, 0, 0}, offset[2] = {0, 0};
    int counts[3] = {0, 0, 0}, flag = 0, mode = 0;
    const char* label = nullptr;
    // The current value (paramGetValue) for one, the value at the render time for the rest.
    g_params->paramGetValue(param_handle(effect, "colour"), &colour[0], &colour[1], &colour[2], &colour[3]);
    g_params->paramGetValueAtTime(param_handle(effect, "offset"), args.time, &offset[0], &offset[1]);
    g_params->paramGetValueAtTime(param_handle(effect, "counts"), args.time, &counts[0], &counts[1], &counts[2]);
    g_params->paramGetValueAtTime(param_handle(effect, "flag"), args.time, &flag);
    g_params->paramGetValueAtTime(param_handle(effect, "mode"), args.time, &mode);
    g_params->paramGetValueAtTime(param_handle(effect, "label"), args.time, &label);
    const float value[4] = {static_cast<float>(colour[0] + offset[0]),
                            static_cast<float>(colour[1] + offset[1] + counts[1]),
                            static_cast<float>(colour[2] + flag + mode),
                            static_cast<float>(colour[3] + (label ? std::strlen(label) : 0))};
    return map_source(effect, in, [&](const float*, float* o) {
      for (int c = 0; c < 4; ++c) o[c] = value[c];
    });
  }
  return kOfxStatReplyDefault;
}

OfxPlugin g_plugins[] = {
    {kOfxImageEffectPluginApi, 1, "org.mien.test.Invert", 1, 0, set_host, invert_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.TemporalMix", 1, 0, set_host, temporal_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.Fail", 1, 0, set_host, fail_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.FullScaleOnly", 1, 0, set_host, full_scale_main},
    {kOfxImageEffectPluginApi, 1, "org.mien.test.Params", 1, 0, set_host, params_main},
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
