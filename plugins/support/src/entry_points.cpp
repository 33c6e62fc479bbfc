// The two symbols a bundle made with this layer exports (mien_add_ofx_bundle() hides the
// rest). The plug-ins are the ones the bundle lists in mien::ofx::bundle_plugins().
#include <vector>

#include "mien/ofx/effect.hpp"

namespace {

// Copies the bundle's list once; a failure there (it allocates) reports no plug-ins rather
// than letting an exception reach the host.
std::vector<OfxPlugin>* plugins() noexcept {
  static std::vector<OfxPlugin>* list = []() noexcept -> std::vector<OfxPlugin>* {
    try {
      return new std::vector<OfxPlugin>(mien::ofx::bundle_plugins());
    } catch (...) {
      return nullptr;
    }
  }();
  return list;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int OfxGetNumberOfPlugins(void) {
  std::vector<OfxPlugin>* list = plugins();
  return list ? static_cast<int>(list->size()) : 0;
}

__attribute__((visibility("default"))) OfxPlugin* OfxGetPlugin(int nth) {
  std::vector<OfxPlugin>* list = plugins();
  if (!list || nth < 0 || nth >= static_cast<int>(list->size())) return nullptr;
  return &(*list)[nth];
}

}  // extern "C"
