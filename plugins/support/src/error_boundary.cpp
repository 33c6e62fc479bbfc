#include "mien/ofx/error_boundary.hpp"

#include <new>

#include "mien/base/error.hpp"
#include "mien/ofx/messages.hpp"
#include "mien/ofx/status_error.hpp"

namespace mien::ofx {

namespace {

void report(void* instance, const char* text) noexcept {
  if (instance)
    set_persistent_message(instance, kOfxMessageError, text);
  else
    post_message(nullptr, kOfxMessageError, text);
}

}  // namespace

OfxStatus guarded(void* instance, const std::function<OfxStatus()>& action) noexcept {
  try {
    return action();
  } catch (const Error& e) {
    report(instance, e.what());
    return kOfxStatFailed;
  } catch (const StatusError& e) {
    report(instance, e.what());
    return e.status();
  } catch (const std::bad_alloc&) {
    report(instance, "out of memory");
    return kOfxStatErrMemory;
  } catch (const std::exception& e) {
    report(instance, e.what());
    return kOfxStatFailed;
  } catch (...) {
    report(instance, "unknown exception");
    return kOfxStatFailed;
  }
}

}  // namespace mien::ofx
