#include "host.hpp"

#include <atomic>
#include <cstring>
#include <set>

#include "ofxImageEffect.h"
#include "ofxProperty.h"
#include "property_set.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

PropertySet& host_properties() {
  static PropertySet props = [] {
    PropertySet p;
    p.set_string(kOfxPropType, {kOfxTypeImageEffectHost});
    p.set_string(kOfxPropName, {"org.mien.mien-render"});
    p.set_string(kOfxPropLabel, {"mien-render"});
    p.set_int(kOfxPropAPIVersion, {1, 4});
    p.set_int(kOfxPropVersion, {0, 1, 0});
    p.set_string(kOfxPropVersionLabel, {"0.1.0"});
    p.set_int(kOfxImageEffectHostPropIsBackground, {1});
    p.set_int(kOfxImageEffectPropSupportsOverlays, {0});
    p.set_int(kOfxImageEffectPropSupportsMultiResolution, {1});
    // Plug-ins may be tiled: whole regions of definition, or render windows of --tile WxH.
    p.set_int(kOfxImageEffectPropSupportsTiles, {1});
    p.set_int(kOfxImageEffectPropTemporalClipAccess, {1});
    // Images are RGBA between nodes; clips that take RGB or Alpha only get them mapped.
    p.set_string(kOfxImageEffectPropSupportedComponents,
                 {kOfxImageComponentRGBA, kOfxImageComponentRGB, kOfxImageComponentAlpha});
    p.set_string(kOfxImageEffectPropSupportedContexts,
                 {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral});
    p.set_string(kOfxImageEffectPropSupportedPixelDepths, {kOfxBitDepthFloat});
    p.set_int(kOfxImageEffectPropSupportsMultipleClipDepths, {0});
    p.set_int(kOfxImageEffectPropSupportsMultipleClipPARs, {0});
    p.set_int(kOfxImageEffectPropSetableFrameRate, {0});
    p.set_int(kOfxImageEffectPropSetableFielding, {0});
    p.set_int(kOfxImageEffectInstancePropSequentialRender, {1});
    p.set_string(kOfxImageEffectHostPropNativeOrigin, {kOfxHostNativeOriginBottomLeft});
    p.set_int(kOfxParamHostPropSupportsCustomAnimation, {0});
    p.set_int(kOfxParamHostPropSupportsStringAnimation, {0});
    p.set_int(kOfxParamHostPropSupportsBooleanAnimation, {0});
    p.set_int(kOfxParamHostPropSupportsChoiceAnimation, {0});
    p.set_int(kOfxParamHostPropSupportsCustomInteract, {0});
    p.set_int(kOfxParamHostPropMaxParameters, {-1});
    p.set_int(kOfxParamHostPropMaxPages, {0});
    p.set_int(kOfxParamHostPropPageRowColumnCount, {0, 0});
    return p;
  }();
  return props;
}

bool is(const char* name, const char* suite) { return name && std::strcmp(name, suite) == 0; }

std::set<std::string>& withheld_suites() {
  static std::set<std::string> names;
  return names;
}

// No interact suite: a batch host draws nothing, and plug-ins must cope with a NULL suite.
const void* fetch_suite(OfxPropertySetHandle host, const char* name, int version) {
  if (host != host_properties().handle()) return nullptr;
  if (name && withheld_suites().count(name)) return nullptr;
  if (is(name, kOfxPropertySuite) && version == 1) return property_suite();
  if (is(name, kOfxImageEffectSuite) && version == 1) return image_effect_suite();
  if (is(name, kOfxParameterSuite) && version == 1) return parameter_suite();
  if (is(name, kOfxMemorySuite) && version == 1) return memory_suite();
  if (is(name, kOfxMultiThreadSuite) && version == 1) return multithread_suite();
  if (is(name, kOfxMessageSuite) && (version == 1 || version == 2)) return message_suite();
  if (is(name, kOfxProgressSuite) && version == 1) return progress_suite_v1();
  if (is(name, kOfxProgressSuite) && version == 2) return progress_suite_v2();
  if (is(name, kOfxTimeLineSuite) && version == 1) return timeline_suite();
  return nullptr;
}

std::atomic<double> g_first{1};
std::atomic<double> g_last{1};

}  // namespace

void set_temporal_clip_access(bool offered) {
  host_properties().set_int(kOfxImageEffectPropTemporalClipAccess, {offered ? 1 : 0});
}

void set_supported_pixel_depths(const std::vector<std::string>& depths) {
  host_properties().set_string(kOfxImageEffectPropSupportedPixelDepths, depths);
}

void withhold_suite(const std::string& name) { withheld_suites().insert(name); }

OfxHost* ofx_host() {
  static OfxHost host{host_properties().handle(), fetch_suite};
  return &host;
}

void set_timeline_bounds(double first, double last) {
  g_first = first;
  g_last = last;
}

void timeline_bounds(double* first, double* last) {
  *first = g_first;
  *last = g_last;
}

}  // namespace mien::render
