#include "thread_pool.hpp"

namespace mien::render {

ThreadPool::ThreadPool(unsigned workers) {
  if (workers == 0) workers = 1;
  for (unsigned i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void ThreadPool::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    job();
  }
}

void ThreadPool::run(unsigned count, const std::function<void(unsigned)>& task) {
  std::mutex done_mutex;
  std::condition_variable done;
  unsigned remaining = count;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (unsigned i = 0; i < count; ++i) {
      queue_.emplace_back([&, i] {
        task(i);
        std::lock_guard<std::mutex> done_lock(done_mutex);
        if (--remaining == 0) done.notify_all();
      });
    }
  }
  wake_.notify_all();
  std::unique_lock<std::mutex> lock(done_mutex);
  done.wait(lock, [&] { return remaining == 0; });
}

}  // namespace mien::render
