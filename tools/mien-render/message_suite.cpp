// Message suite, V1 and V2 in one struct. Errors are kept with the action that posted
// them and reported with its failure (node, frame, message); warnings and messages are
// printed as they come; a question gets "no" (nobody is there to answer).
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>

#include "action_context.hpp"
#include "host_objects.hpp"
#include "plugin_cache.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

std::string format(const char* format, va_list args) {
  if (!format) return "";
  va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  if (size <= 0) return "";
  std::string text(static_cast<size_t>(size), '\0');
  std::vsnprintf(text.data(), text.size() + 1, format, args);
  return text;
}

std::string who(void* handle) {
  Effect* effect = Effect::from(handle);
  if (!effect) return "plug-in";
  if (!effect->node_name.empty()) return "node '" + effect->node_name + "'";
  return effect->plugin() ? effect->plugin()->identifier() : "plug-in";
}

bool is(const char* type, const char* name) { return type && std::strcmp(type, name) == 0; }

OfxStatus post(void* handle, const char* type, const std::string& text) {
  if (is(type, kOfxMessageQuestion)) return kOfxStatReplyNo;
  if (is(type, kOfxMessageError) || is(type, kOfxMessageFatal)) {
    if (ActionContext* context = current_action()) {
      context->messages.emplace_back(type, text);
      return kOfxStatOK;
    }
    std::fprintf(stderr, "mien-render: %s: error: %s\n", who(handle).c_str(), text.c_str());
    return kOfxStatOK;
  }
  if (is(type, kOfxMessageLog)) return kOfxStatOK;
  std::fprintf(stderr, "mien-render: %s: %s: %s\n", who(handle).c_str(),
               is(type, kOfxMessageWarning) ? "warning" : "message", text.c_str());
  return kOfxStatOK;
}

OfxStatus message(void* handle, const char* type, const char*, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const std::string text = format(fmt, args);
  va_end(args);
  return post(handle, type, text);
}

OfxStatus set_persistent_message(void* handle, const char* type, const char*, const char* fmt,
                                 ...) {
  Effect* effect = Effect::from(handle);
  if (!effect || effect->kind() != Effect::Kind::instance) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, fmt);
  const std::string text = format(fmt, args);
  va_end(args);
  effect->set_persistent_message(type ? type : kOfxMessageError, text);
  if (ActionContext* context = current_action(); context && context->effect == effect)
    context->messages.emplace_back(type ? type : kOfxMessageError, text);
  if (!is(type, kOfxMessageError) && !is(type, kOfxMessageFatal)) return post(handle, type, text);
  if (!current_action())
    std::fprintf(stderr, "mien-render: %s: error: %s\n", who(handle).c_str(), text.c_str());
  return kOfxStatOK;
}

OfxStatus clear_persistent_message(void* handle) {
  Effect* effect = Effect::from(handle);
  if (!effect || effect->kind() != Effect::Kind::instance) return kOfxStatErrBadHandle;
  effect->clear_persistent_message();
  return kOfxStatOK;
}

const OfxMessageSuiteV2 kSuite = {message, set_persistent_message, clear_persistent_message};

}  // namespace

const OfxMessageSuiteV2* message_suite() { return &kSuite; }

}  // namespace mien::render
