#include "mien/ofx/suites.hpp"

namespace mien::ofx {

HostSuites& suites() {
  static HostSuites instance;
  return instance;
}

void set_host(OfxHost* host) { suites().host = host; }

namespace {

template <typename Suite>
const Suite* fetch(const char* name, int version) {
  OfxHost* host = suites().host;
  if (!host || !host->fetchSuite) return nullptr;
  return static_cast<const Suite*>(host->fetchSuite(host->host, name, version));
}

}  // namespace

void fetch_suites() {
  HostSuites& s = suites();
  s.property = fetch<OfxPropertySuiteV1>(kOfxPropertySuite, 1);
  s.image_effect = fetch<OfxImageEffectSuiteV1>(kOfxImageEffectSuite, 1);
  s.parameter = fetch<OfxParameterSuiteV1>(kOfxParameterSuite, 1);
  s.memory = fetch<OfxMemorySuiteV1>(kOfxMemorySuite, 1);
  s.multithread = fetch<OfxMultiThreadSuiteV1>(kOfxMultiThreadSuite, 1);
  s.message_v2 = fetch<OfxMessageSuiteV2>(kOfxMessageSuite, 2);
  s.message_v1 = fetch<OfxMessageSuiteV1>(kOfxMessageSuite, 1);
  s.progress_v2 = fetch<OfxProgressSuiteV2>(kOfxProgressSuite, 2);
  s.progress_v1 = fetch<OfxProgressSuiteV1>(kOfxProgressSuite, 1);
  s.timeline = fetch<OfxTimeLineSuiteV1>(kOfxTimeLineSuite, 1);
}

void check(OfxStatus status, const char* call) {
  if (status != kOfxStatOK)
    throw StatusError(status, std::string(call) + " failed with status " + std::to_string(status));
}

}  // namespace mien::ofx
