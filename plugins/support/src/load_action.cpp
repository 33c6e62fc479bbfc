// Compiled for plain x86-64 (plugins/support/CMakeLists.txt): this runs on the CPUs that the
// rest of the bundle's code may not run on, so it asks the host's message suite itself.
#include "load_action.hpp"

#include "mien/base/cpu_level.hpp"
#include "mien/ofx/suites.hpp"

namespace mien::ofx {

OfxStatus load_action() noexcept {
  if (const char* problem = cpu_level_problem()) {
    OfxHost* host = suites().host;
    if (host && host->fetchSuite) {
      auto* messages = static_cast<const OfxMessageSuiteV1*>(host->fetchSuite(host->host, kOfxMessageSuite, 1));
      if (messages && messages->message) messages->message(nullptr, kOfxMessageError, "", "%s", problem);
    }
    return kOfxStatFailed;
  }
  fetch_suites();
  return suites().property && suites().image_effect ? kOfxStatOK : kOfxStatErrMissingHostFeature;
}

}  // namespace mien::ofx
