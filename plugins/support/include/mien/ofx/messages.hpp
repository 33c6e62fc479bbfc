// Messages to the user through the host's message suite: V2 when the host has it, V1
// otherwise (V1 has no persistent messages: they become ordinary ones), nothing when the
// host has neither. Never throws: it is what the error boundary reports failures with.
#pragma once

#include <string>

#include "ofxMessage.h"

namespace mien::ofx {

// `handle`: the effect instance or descriptor, or nullptr. `type`: kOfxMessageError, ...
void post_message(void* handle, const char* type, const std::string& text) noexcept;
// Stays on the instance (a node drawn red) until cleared.
void set_persistent_message(void* instance, const char* type, const std::string& text) noexcept;
void clear_persistent_message(void* instance) noexcept;

}  // namespace mien::ofx
