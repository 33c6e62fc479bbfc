// The error boundary every entry point goes through: whatever the action throws, nothing
// crosses into the host.
//   mien::Error        -> persistent error message (its text), kOfxStatFailed
//   StatusError        -> persistent error message, its status
//   std::bad_alloc     -> persistent "out of memory" message, kOfxStatErrMemory
//   any other          -> persistent error message (what() when there is one), kOfxStatFailed
#pragma once

#include <functional>

#include "ofxCore.h"

namespace mien::ofx {

// `instance`: where the persistent message goes (nullptr outside instances: then an
// ordinary error message).
OfxStatus guarded(void* instance, const std::function<OfxStatus()>& action) noexcept;

}  // namespace mien::ofx
