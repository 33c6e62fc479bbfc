// The load action: the CPU check first, then the suites.
#pragma once

#include "ofxCore.h"

namespace mien::ofx {

// kOfxStatFailed, with an error message to the host, when this CPU lacks the build's
// x86-64 level; never exits the process (a plug-in must not take its host down).
OfxStatus load_action() noexcept;

}  // namespace mien::ofx
