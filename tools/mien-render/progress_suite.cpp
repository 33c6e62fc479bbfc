// Progress suite: a one-line bar on the terminal (nothing when stderr is not a terminal,
// so logs and farm output stay clean). Batch renders are never cancelled from here.
#include <unistd.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "host_objects.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

std::mutex g_mutex;
std::map<void*, std::string>& labels() {
  static std::map<void*, std::string> all;
  return all;
}
const bool g_terminal = isatty(STDERR_FILENO);

OfxStatus start(void* instance, const char* label) {
  if (!Effect::from(instance)) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(g_mutex);
  labels()[instance] = label ? label : "";
  return kOfxStatOK;
}

OfxStatus start_v2(void* instance, const char* message, const char*) {
  return start(instance, message);
}

OfxStatus update(void* instance, double progress) {
  if (!Effect::from(instance)) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(g_mutex);
  auto it = labels().find(instance);
  if (it == labels().end()) return kOfxStatErrBadHandle;
  if (g_terminal) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * std::min(1.0, std::max(0.0, progress)));
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%", it->second.c_str(), filled,
                 "##############################", kWidth - filled, "", 100 * progress);
    std::fflush(stderr);
  }
  return kOfxStatOK;
}

OfxStatus end(void* instance) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!labels().erase(instance)) return kOfxStatErrBadHandle;
  if (g_terminal) std::fprintf(stderr, "\n");
  return kOfxStatOK;
}

const OfxProgressSuiteV1 kSuiteV1 = {start, update, end};
const OfxProgressSuiteV2 kSuiteV2 = {start_v2, update, end};

}  // namespace

const OfxProgressSuiteV1* progress_suite_v1() { return &kSuiteV1; }
const OfxProgressSuiteV2* progress_suite_v2() { return &kSuiteV2; }

}  // namespace mien::render
