#include "mien/ofx/progress.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

Progress::Progress(void* instance, const std::string& label) : instance_(instance) {
  const HostSuites& s = suites();
  if (s.progress_v2 && s.progress_v2->progressStart)
    started_ = s.progress_v2->progressStart(instance, label.c_str(), "") == kOfxStatOK;
  else if (s.progress_v1 && s.progress_v1->progressStart)
    started_ = s.progress_v1->progressStart(instance, label.c_str()) == kOfxStatOK;
}

Progress::~Progress() {
  if (!started_) return;
  const HostSuites& s = suites();
  if (s.progress_v2) s.progress_v2->progressEnd(instance_);
  else if (s.progress_v1) s.progress_v1->progressEnd(instance_);
}

bool Progress::update(double fraction) {
  if (!started_) return true;
  const HostSuites& s = suites();
  // V1 and V2 share progressUpdate's place and meaning.
  const OfxStatus status = s.progress_v2 ? s.progress_v2->progressUpdate(instance_, fraction)
                                         : s.progress_v1->progressUpdate(instance_, fraction);
  return status != kOfxStatReplyNo;
}

}  // namespace mien::ofx
