// Multithread suite over a pool of worker threads (one per CPU the render may use).
#include <memory>
#include <mutex>
#include <set>

#include "suites.hpp"
#include "thread_pool.hpp"

namespace mien::render {

namespace {

unsigned g_cpus = std::max(1u, std::thread::hardware_concurrency());
thread_local bool t_spawned = false;
thread_local unsigned t_index = 0;

ThreadPool& pool() {
  static ThreadPool instance(g_cpus);
  return instance;
}

// Mutexes handed to plug-ins; recursive because the suite's lock counts nest.
struct HostMutex {
  std::recursive_mutex mutex;
};
std::mutex g_mutexes_mutex;
std::set<HostMutex*>& mutexes() {
  static std::set<HostMutex*> all;
  return all;
}
HostMutex* lookup(OfxMutexHandle handle) {
  std::lock_guard<std::mutex> lock(g_mutexes_mutex);
  auto* m = reinterpret_cast<HostMutex*>(handle);
  return mutexes().count(m) ? m : nullptr;
}

OfxStatus multi_thread(OfxThreadFunctionV1 func, unsigned int n, void* arg) {
  if (!func) return kOfxStatFailed;
  if (t_spawned) return kOfxStatErrExists;  // not re-entrant, as specified
  if (n == 0) return kOfxStatOK;
  if (n == 1) {
    // Nothing to share: run on the calling thread, seen as spawned thread 0.
    t_spawned = true;
    t_index = 0;
    func(0, 1, arg);
    t_spawned = false;
    return kOfxStatOK;
  }
  pool().run(n, [&](unsigned i) {
    t_spawned = true;
    t_index = i;
    func(i, n, arg);
    t_spawned = false;
    t_index = 0;
  });
  return kOfxStatOK;
}

OfxStatus num_cpus(unsigned int* n) {
  if (!n) return kOfxStatFailed;
  *n = g_cpus;
  return kOfxStatOK;
}

OfxStatus thread_index(unsigned int* index) {
  if (!index) return kOfxStatFailed;
  *index = t_spawned ? t_index : 0;
  return kOfxStatOK;
}

int is_spawned() { return t_spawned ? 1 : 0; }

OfxStatus mutex_create(OfxMutexHandle* handle, int lock_count) {
  if (!handle) return kOfxStatErrBadHandle;
  auto* m = new HostMutex;
  for (int i = 0; i < lock_count; ++i) m->mutex.lock();
  std::lock_guard<std::mutex> lock(g_mutexes_mutex);
  mutexes().insert(m);
  *handle = reinterpret_cast<OfxMutexHandle>(m);
  return kOfxStatOK;
}

OfxStatus mutex_destroy(const OfxMutexHandle handle) {
  std::lock_guard<std::mutex> lock(g_mutexes_mutex);
  auto* m = reinterpret_cast<HostMutex*>(handle);
  if (!mutexes().erase(m)) return kOfxStatErrBadHandle;
  delete m;
  return kOfxStatOK;
}

OfxStatus mutex_lock(const OfxMutexHandle handle) {
  HostMutex* m = lookup(handle);
  if (!m) return kOfxStatErrBadHandle;
  m->mutex.lock();
  return kOfxStatOK;
}

OfxStatus mutex_unlock(const OfxMutexHandle handle) {
  HostMutex* m = lookup(handle);
  if (!m) return kOfxStatErrBadHandle;
  m->mutex.unlock();
  return kOfxStatOK;
}

OfxStatus mutex_try_lock(const OfxMutexHandle handle) {
  HostMutex* m = lookup(handle);
  if (!m) return kOfxStatErrBadHandle;
  return m->mutex.try_lock() ? kOfxStatOK : kOfxStatFailed;
}

const OfxMultiThreadSuiteV1 kSuite = {multi_thread, num_cpus,     thread_index,
                                      is_spawned,   mutex_create, mutex_destroy,
                                      mutex_lock,   mutex_unlock, mutex_try_lock};

}  // namespace

void set_multithread_cpus(unsigned count) { g_cpus = std::max(1u, count); }

const OfxMultiThreadSuiteV1* multithread_suite() { return &kSuite; }

}  // namespace mien::render
