// A fixed set of worker threads that run batches of indexed tasks: the multithread
// suite's threads, started once and reused by every multiThread call.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mien::render {

class ThreadPool {
 public:
  explicit ThreadPool(unsigned workers);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()); }
  // Runs task(0) ... task(count - 1) on the workers and returns when all have returned.
  // Must not be called from a worker (the batch could wait on itself).
  void run(unsigned count, const std::function<void(unsigned)>& task);

 private:
  void work();
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool stopping_ = false;
};

}  // namespace mien::render
