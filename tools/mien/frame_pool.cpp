#include "frame_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "progress.hpp"

namespace mien::cli {

int thread_count(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void for_each_frame(const std::vector<int>& frames, int threads, const std::string& label,
                    const std::function<void(int frame)>& render) {
  ProgressBar bar(label);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards the bar, `done` and the first error
  std::exception_ptr error;
  int done = 0;
  const auto work = [&] {
    for (size_t i = next++; i < frames.size() && !failed; i = next++) {
      try {
        render(frames[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      bar.update(++done, static_cast<int>(frames.size()));
    }
  };
  const int count = std::clamp(threads, 1, static_cast<int>(std::max<size_t>(1, frames.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < count; ++i) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  bar.finish();
  if (error) std::rethrow_exception(error);
}

}  // namespace mien::cli
