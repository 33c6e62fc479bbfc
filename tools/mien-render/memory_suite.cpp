// Memory suite: aligned blocks from the C heap, remembered so that a bad pointer passed
// back is refused instead of freed.
#include <cstdlib>
#include <mutex>
#include <set>

#include "suites.hpp"

namespace mien::render {

namespace {

constexpr size_t kAlignment = 64;  // a cache line; more than any vector type needs
std::mutex g_mutex;
std::set<void*>& blocks() {
  static std::set<void*> all;
  return all;
}

OfxStatus memory_alloc(void*, size_t bytes, void** data) {
  if (!data) return kOfxStatErrBadHandle;
  const size_t rounded = (std::max<size_t>(bytes, 1) + kAlignment - 1) / kAlignment * kAlignment;
  void* block = std::aligned_alloc(kAlignment, rounded);
  *data = block;
  if (!block) return kOfxStatErrMemory;
  std::lock_guard<std::mutex> lock(g_mutex);
  blocks().insert(block);
  return kOfxStatOK;
}

OfxStatus memory_free(void* data) {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (!blocks().erase(data)) return kOfxStatErrBadHandle;
  }
  std::free(data);
  return kOfxStatOK;
}

const OfxMemorySuiteV1 kSuite = {memory_alloc, memory_free};

}  // namespace

const OfxMemorySuiteV1* memory_suite() { return &kSuite; }

}  // namespace mien::render
