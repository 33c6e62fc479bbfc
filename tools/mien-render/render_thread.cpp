#include "render_thread.hpp"

#include <system_error>

namespace mien::render {

RenderThread::RenderThread(std::function<void()> body) : body_(std::move(body)) {
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, kStackBytes);
  const int status = pthread_create(&thread_, &attributes, &RenderThread::run, this);
  pthread_attr_destroy(&attributes);
  if (status != 0)
    throw std::system_error(status, std::generic_category(), "cannot start a render thread");
}

RenderThread::~RenderThread() { pthread_join(thread_, nullptr); }

void* RenderThread::run(void* self) {
  static_cast<RenderThread*>(self)->body_();  // the body catches its own exceptions
  return nullptr;
}

}  // namespace mien::render
