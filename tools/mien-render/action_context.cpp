#include "action_context.hpp"

#include "host_objects.hpp"
#include "ofxMessage.h"

namespace mien::render {

namespace {
thread_local ActionContext* t_current = nullptr;
}

ActionContext* current_action() { return t_current; }

ActionScope::ActionScope(Effect* effect, std::string action, std::optional<double> time)
    : previous_(t_current) {
  context_.effect = effect;
  context_.action = std::move(action);
  context_.time = time;
  t_current = &context_;
}

ActionScope::~ActionScope() { t_current = previous_; }

std::string status_name(OfxStatus status) {
  switch (status) {
    case kOfxStatOK: return "kOfxStatOK";
    case kOfxStatFailed: return "kOfxStatFailed";
    case kOfxStatErrFatal: return "kOfxStatErrFatal";
    case kOfxStatErrUnknown: return "kOfxStatErrUnknown";
    case kOfxStatErrMissingHostFeature: return "kOfxStatErrMissingHostFeature";
    case kOfxStatErrUnsupported: return "kOfxStatErrUnsupported";
    case kOfxStatErrExists: return "kOfxStatErrExists";
    case kOfxStatErrFormat: return "kOfxStatErrFormat";
    case kOfxStatErrMemory: return "kOfxStatErrMemory";
    case kOfxStatErrBadHandle: return "kOfxStatErrBadHandle";
    case kOfxStatErrBadIndex: return "kOfxStatErrBadIndex";
    case kOfxStatErrValue: return "kOfxStatErrValue";
    case kOfxStatReplyYes: return "kOfxStatReplyYes";
    case kOfxStatReplyNo: return "kOfxStatReplyNo";
    case kOfxStatReplyDefault: return "kOfxStatReplyDefault";
    default: return "status " + std::to_string(status);
  }
}

std::string failure_text(Effect* effect, const ActionContext& context, OfxStatus status) {
  // A status other than the plain failure is worth naming next to the message.
  const std::string suffix = status == kOfxStatFailed ? "" : " (" + status_name(status) + ")";
  // This action's own messages first: another frame of the same instance, on another
  // thread, may have set the instance's persistent message meanwhile.
  for (auto it = context.messages.rbegin(); it != context.messages.rend(); ++it)
    if (it->first == kOfxMessageError || it->first == kOfxMessageFatal) return it->second + suffix;
  if (effect) {
    if (auto message = effect->persistent_message())
      if (message->first == kOfxMessageError || message->first == kOfxMessageFatal)
        return message->second + suffix;
  }
  return "the plug-in returned " + status_name(status);
}

}  // namespace mien::render
