// Threads that render frames. Evaluating a node renders its inputs first, one call deeper per
// node of the graph's longest chain (bounded by kMaxGraphDepth, graph.hpp); these threads'
// stacks are sized for that depth, with room for a sanitizer's larger frames, rather than
// left at the platform's default (8 MB, or whatever `ulimit -s` says for the main thread).
#pragma once

#include <functional>

#include <pthread.h>

namespace mien::render {

class RenderThread {
 public:
  // Starts `body` on a new thread; throws std::system_error when the thread cannot start.
  explicit RenderThread(std::function<void()> body);
  ~RenderThread();  // joins
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  static constexpr size_t kStackBytes = size_t{256} << 20;  // reserved, touched only as used

 private:
  static void* run(void* self);
  std::function<void()> body_;
  pthread_t thread_{};
};

}  // namespace mien::render
