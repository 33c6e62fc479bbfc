// A suite call that failed, or a status a plug-in wants to return from deep inside an
// action: the error boundary returns `status()` to the host.
#pragma once

#include <stdexcept>
#include <string>

#include "ofxCore.h"

namespace mien::ofx {

class StatusError : public std::runtime_error {
 public:
  StatusError(OfxStatus status, const std::string& what) : std::runtime_error(what), status_(status) {}
  OfxStatus status() const { return status_; }

 private:
  OfxStatus status_;
};

// Throws StatusError when `status` is not kOfxStatOK; `call` names the suite function.
void check(OfxStatus status, const char* call);

}  // namespace mien::ofx
