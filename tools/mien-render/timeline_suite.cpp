// Timeline suite: a batch render has no user moving the time, so the current time is the
// time of the action being run and the timeline cannot be moved.
#include "action_context.hpp"
#include "host.hpp"
#include "host_objects.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

OfxStatus get_time(void* instance, double* time) {
  if (!Effect::from(instance)) return kOfxStatErrBadHandle;
  if (!time) return kOfxStatFailed;
  ActionContext* context = current_action();
  double first = 0, last = 0;
  timeline_bounds(&first, &last);
  *time = context && context->time ? *context->time : first;
  return kOfxStatOK;
}

OfxStatus goto_time(void* instance, double) {
  if (!Effect::from(instance)) return kOfxStatErrBadHandle;
  return kOfxStatFailed;  // the render decides the time
}

OfxStatus get_time_bounds(void* instance, double* first, double* last) {
  if (!Effect::from(instance)) return kOfxStatErrBadHandle;
  if (!first || !last) return kOfxStatFailed;
  timeline_bounds(first, last);
  return kOfxStatOK;
}

const OfxTimeLineSuiteV1 kSuite = {get_time, goto_time, get_time_bounds};

}  // namespace

const OfxTimeLineSuiteV1* timeline_suite() { return &kSuite; }

}  // namespace mien::render
