#include "mien/ofx/messages.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

// The text goes through "%s": a message holding '%' must not be read as a format.
void post_message(void* handle, const char* type, const std::string& text) noexcept {
  const HostSuites& s = suites();
  if (s.message_v2 && s.message_v2->message)
    s.message_v2->message(handle, type, "", "%s", text.c_str());
  else if (s.message_v1 && s.message_v1->message)
    s.message_v1->message(handle, type, "", "%s", text.c_str());
}

void set_persistent_message(void* instance, const char* type, const std::string& text) noexcept {
  const HostSuites& s = suites();
  if (s.message_v2 && s.message_v2->setPersistentMessage)
    s.message_v2->setPersistentMessage(instance, type, "", "%s", text.c_str());
  else
    post_message(instance, type, text);
}

void clear_persistent_message(void* instance) noexcept {
  const HostSuites& s = suites();
  if (s.message_v2 && s.message_v2->clearPersistentMessage) s.message_v2->clearPersistentMessage(instance);
}

}  // namespace mien::ofx
