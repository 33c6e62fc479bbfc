// The host's suites, fetched once in the load action. Any of them may be missing (some
// hosts hand out partial or null suites): code asks with require(), which throws a
// StatusError(kOfxStatErrMissingHostFeature) naming the suite, or checks the pointer.
#pragma once

#include "mien/ofx/status_error.hpp"
#include "ofxImageEffect.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"
#include "ofxProperty.h"
#include "ofxTimeLine.h"

namespace mien::ofx {

struct HostSuites {
  OfxHost* host = nullptr;
  const OfxPropertySuiteV1* property = nullptr;
  const OfxImageEffectSuiteV1* image_effect = nullptr;
  const OfxParameterSuiteV1* parameter = nullptr;
  const OfxMemorySuiteV1* memory = nullptr;
  const OfxMultiThreadSuiteV1* multithread = nullptr;
  const OfxMessageSuiteV1* message_v1 = nullptr;
  const OfxMessageSuiteV2* message_v2 = nullptr;
  const OfxProgressSuiteV1* progress_v1 = nullptr;
  const OfxProgressSuiteV2* progress_v2 = nullptr;
  const OfxTimeLineSuiteV1* timeline = nullptr;
};

HostSuites& suites();

// OfxPlugin::setHost of every plug-in made with this layer.
void set_host(OfxHost* host);
// Fetches every suite the layer knows (missing ones stay null).
void fetch_suites();

template <typename Suite>
const Suite& require(const Suite* suite, const char* name) {
  if (!suite) throw StatusError(kOfxStatErrMissingHostFeature, std::string("the host has no ") + name);
  return *suite;
}

inline const OfxPropertySuiteV1& property_suite() {
  return require(suites().property, "property suite");
}
inline const OfxImageEffectSuiteV1& image_effect_suite() {
  return require(suites().image_effect, "image effect suite");
}
inline const OfxParameterSuiteV1& parameter_suite() {
  return require(suites().parameter, "parameter suite");
}

}  // namespace mien::ofx
