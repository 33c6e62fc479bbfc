#include <cstring>

#include "load_action.hpp"
#include "mien/ofx/effect.hpp"
#include "mien/ofx/error_boundary.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/suites.hpp"

namespace mien::ofx {

void FramesNeeded::add(const std::string& clip, double first, double last) {
  auto it = ranges_.begin();
  while (it != ranges_.end() && it->first != clip) ++it;
  if (it == ranges_.end()) it = ranges_.insert(ranges_.end(), {clip, {}});
  it->second.push_back(first);
  it->second.push_back(last);
  out_.set_doubles(("OfxImageClipPropFrameRange_" + clip).c_str(), it->second);
  any_ = true;
}

void RegionsOfInterest::set(const std::string& clip, const OfxRectD& region) {
  out_.set_doubles(("OfxImageClipPropRoI_" + clip).c_str(), {region.x1, region.y1, region.x2, region.y2});
  any_ = true;
}

namespace {

bool is(const char* action, const char* name) { return std::strcmp(action, name) == 0; }

PropertySet effect_props(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = nullptr;
  check(image_effect_suite().getPropertySet(effect, &props), "getPropertySet");
  return PropertySet(props);
}

}  // namespace

std::string Effect::context() const {
  return effect_props(handle_).get_string(kOfxImageEffectPropContext);
}

namespace {

Effect* instance_of(OfxImageEffectHandle effect) {
  return static_cast<Effect*>(effect_props(effect).get_pointer(kOfxPropInstanceData));
}

Effect& require_instance(OfxImageEffectHandle effect) {
  Effect* instance = instance_of(effect);
  if (!instance) throw StatusError(kOfxStatErrBadHandle, "no instance data on this effect");
  return *instance;
}

// Whether the host hands plug-ins other frames than the one rendered (a host that does not
// say is taken not to).
bool host_offers_temporal_access() {
  const OfxHost* host = suites().host;
  return host && host->host &&
         PropertySet(host->host).get_int_or(kOfxImageEffectPropTemporalClipAccess, 0) != 0;
}

// Whether the host hands plug-ins float images (a host that lists no depths is not refused:
// the images' own depth is checked where they are used).
bool host_offers_float_images() {
  const OfxHost* host = suites().host;
  if (!host || !host->host) return true;
  const PropertySet props(host->host);
  int count = 0;
  if (property_suite().propGetDimension(host->host, kOfxImageEffectPropSupportedPixelDepths,
                                        &count) != kOfxStatOK ||
      count <= 0)
    return true;
  for (int i = 0; i < count; ++i)
    if (props.get_string_or(kOfxImageEffectPropSupportedPixelDepths, "", i) == kOfxBitDepthFloat)
      return true;
  return false;
}

void describe(const PluginDefinition& d, OfxImageEffectHandle effect) {
  // A node that reads other frames than the one it renders (a retime) would be handed frame
  // t for every frame it asks in such a host, and render wrong frames in silence: it refuses
  // to load, as the specification has plug-ins refuse a missing feature (as openfx-misc's
  // TimeOffset does), so the host does not offer it.
  if (d.temporal_access && !host_offers_temporal_access())
    throw StatusError(kOfxStatErrMissingHostFeature,
                      std::string(d.label) +
                          " needs temporal clip access (frames other than the one "
                          "rendered), which this host does not offer: it is not loaded");
  if (!host_offers_float_images())
    throw StatusError(
        kOfxStatErrMissingHostFeature,
        std::string(d.label) +
            " works on float images (its flow is signed displacement, "
            "its edits linear light), which this host does not offer: it is not loaded");
  const PropertySet p = effect_props(effect);
  p.set_string(kOfxPropLabel, d.label);
  p.set_string(kOfxImageEffectPluginPropGrouping, d.grouping);
  p.set_string(kOfxPropPluginDescription, d.description);
  p.set_int(kOfxPropVersion, static_cast<int>(d.major_version), 0);
  p.set_int(kOfxPropVersion, static_cast<int>(d.minor_version), 1);
  for (size_t i = 0; i < d.contexts.size(); ++i)
    p.set_string(kOfxImageEffectPropSupportedContexts, d.contexts[i], static_cast<int>(i));
  p.set_string(kOfxImageEffectPropSupportedPixelDepths, kOfxBitDepthFloat);
  p.set_string(kOfxImageEffectPluginRenderThreadSafety, d.thread_safety);
  // Not asked of the host: Expression Flow and Boundary Blend split a frame over the
  // multithread suite themselves (host_row_bands), once the frame's mesh and plan are made.
  p.set_int(kOfxImageEffectPluginPropHostFrameThreading, 0);
  p.set_int(kOfxImageEffectPropSupportsTiles, d.supports_tiles ? 1 : 0);
  p.set_int(kOfxImageEffectPropSupportsMultiResolution, d.multi_resolution ? 1 : 0);
  p.set_int(kOfxImageEffectPropTemporalClipAccess, d.temporal_access ? 1 : 0);
}

RenderArguments render_arguments(const PropertySet& in) {
  RenderArguments args;
  args.time = in.get_double(kOfxPropTime);
  const auto w = in.get_ints(kOfxImageEffectPropRenderWindow, 4);
  args.window = {w[0], w[1], w[2], w[3]};
  args.render_scale = {in.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 0),
                       in.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 1)};
  args.field = in.get_string_or(kOfxImageEffectPropFieldToRender, kOfxImageFieldNone);
  args.sequential = in.get_int_or(kOfxImageEffectPropSequentialRenderStatus, 0) != 0;
  args.interactive = in.get_int_or(kOfxImageEffectPropInteractiveRenderStatus, 0) != 0;
  return args;
}

OfxStatus act(const PluginDefinition& d, const char* action, OfxImageEffectHandle effect,
              const PropertySet& in, const PropertySet& out) {
  if (is(action, kOfxActionLoad)) return load_action();
  if (is(action, kOfxActionUnload)) return kOfxStatOK;
  if (is(action, kOfxActionDescribe)) {
    describe(d, effect);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionDescribeInContext)) {
    if (d.describe_in_context) d.describe_in_context(effect, in.get_string(kOfxImageEffectPropContext));
    return kOfxStatOK;
  }
  if (is(action, kOfxActionCreateInstance)) {
    std::unique_ptr<Effect> instance = d.create(effect);
    effect_props(effect).set_pointer(kOfxPropInstanceData, instance.get());
    instance.release();  // owned through the instance data until the destroy action
    return kOfxStatOK;
  }
  if (is(action, kOfxActionDestroyInstance)) {
    delete instance_of(effect);
    effect_props(effect).set_pointer(kOfxPropInstanceData, nullptr);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionRender)) {
    // A frame that renders is no longer in error: the node stops showing the last failure.
    clear_persistent_message(effect);
    require_instance(effect).render(render_arguments(in));
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionIsIdentity)) {
    auto identity = require_instance(effect).is_identity(render_arguments(in));
    if (!identity) return kOfxStatReplyDefault;
    out.set_string(kOfxPropName, identity->clip);
    out.set_double(kOfxPropTime, identity->time);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionGetRegionOfDefinition)) {
    const OfxPointD scale{in.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 0),
                          in.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 1)};
    auto rod = require_instance(effect).region_of_definition(in.get_double(kOfxPropTime), scale);
    if (!rod) return kOfxStatReplyDefault;
    out.set_doubles(kOfxImageEffectPropRegionOfDefinition, {rod->x1, rod->y1, rod->x2, rod->y2});
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionGetRegionsOfInterest)) {
    RegionsOfInterest rois(out);
    const std::vector<double> window = in.get_doubles(kOfxImageEffectPropRegionOfInterest, 4);
    require_instance(effect).regions_of_interest(in.get_double(kOfxPropTime),
                                                 OfxRectD{window[0], window[1], window[2], window[3]}, rois);
    return rois.any() ? kOfxStatOK : kOfxStatReplyDefault;
  }
  if (is(action, kOfxImageEffectActionGetClipPreferences)) {
    if (!d.frame_varying) return kOfxStatReplyDefault;
    out.set_int(kOfxImageEffectFrameVarying, 1);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionGetFramesNeeded)) {
    FramesNeeded needed(out);
    require_instance(effect).frames_needed(in.get_double(kOfxPropTime), needed);
    return needed.any() ? kOfxStatOK : kOfxStatReplyDefault;
  }
  if (is(action, kOfxActionInstanceChanged)) {
    if (in.get_string_or(kOfxPropType, "") == kOfxTypeParameter)
      require_instance(effect).changed_param(in.get_string(kOfxPropName),
                                             in.get_string_or(kOfxPropChangeReason, ""),
                                             in.get_double_or(kOfxPropTime, 0.0));
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionBeginSequenceRender)) {
    require_instance(effect).begin_sequence(in.get_double(kOfxImageEffectPropFrameRange, 0),
                                            in.get_double(kOfxImageEffectPropFrameRange, 1));
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionEndSequenceRender)) {
    require_instance(effect).end_sequence(in.get_double(kOfxImageEffectPropFrameRange, 0),
                                          in.get_double(kOfxImageEffectPropFrameRange, 1));
    return kOfxStatOK;
  }
  return kOfxStatReplyDefault;
}

}  // namespace

OfxStatus dispatch(const PluginDefinition& definition, const char* action, const void* handle,
                   OfxPropertySetHandle in, OfxPropertySetHandle out) noexcept {
  if (!action) return kOfxStatErrBadHandle;
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  // Messages of actions on an instance become persistent on it; the others are ordinary.
  const bool on_instance = effect && !is(action, kOfxActionDescribe) &&
                           !is(action, kOfxImageEffectActionDescribeInContext) &&
                           !is(action, kOfxActionLoad) && !is(action, kOfxActionUnload);
  return guarded(on_instance ? effect : nullptr, [&] {
    return act(definition, action, effect, PropertySet(in), PropertySet(out));
  });
}

}  // namespace mien::ofx
