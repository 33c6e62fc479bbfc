// The action a thread is running on behalf of the host, so that what a plug-in posts
// through the message suite during it can be reported with the failure it explains.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ofxCore.h"

namespace mien::render {

class Effect;

struct ActionContext {
  Effect* effect = nullptr;
  std::string action;
  std::optional<double> time;
  std::vector<std::pair<std::string, std::string>> messages;  // (type, text)
};

ActionContext* current_action();

class ActionScope {
 public:
  ActionScope(Effect* effect, std::string action, std::optional<double> time);
  ~ActionScope();
  ActionScope(const ActionScope&) = delete;
  ActionScope& operator=(const ActionScope&) = delete;
  ActionContext& context() { return context_; }

 private:
  ActionContext context_;
  ActionContext* previous_;
};

// "kOfxStatFailed", "kOfxStatErrMemory", ... or the number.
std::string status_name(OfxStatus status);

// What went wrong, in the plug-in's own words when it gave any: the last error message
// (persistent or not) posted during the action, else the instance's persistent error
// message, else the status returned.
std::string failure_text(Effect* effect, const ActionContext& context, OfxStatus status);

}  // namespace mien::render
