#include "mien/ofx/threading.hpp"

#include <algorithm>
#include <exception>
#include <mutex>

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

namespace {

struct Bands {
  const OfxRectI* window;
  const std::function<void(int, int)>* rows;
  std::mutex mutex;
  std::exception_ptr error;
};

void run_band(unsigned int index, unsigned int count, void* argument) {
  auto* bands = static_cast<Bands*>(argument);
  const int height = bands->window->y2 - bands->window->y1;
  const int y1 = bands->window->y1 + static_cast<int>(static_cast<long>(height) * index / count);
  const int y2 = bands->window->y1 + static_cast<int>(static_cast<long>(height) * (index + 1) / count);
  try {
    if (y2 > y1) (*bands->rows)(y1, y2);
  } catch (...) {
    // Exceptions must not leave a host thread.
    std::lock_guard<std::mutex> lock(bands->mutex);
    if (!bands->error) bands->error = std::current_exception();
  }
}

}  // namespace

void parallel_rows(const OfxRectI& window, const std::function<void(int, int)>& rows) {
  const int height = window.y2 - window.y1;
  if (height <= 0) return;
  const OfxMultiThreadSuiteV1* threads = suites().multithread;
  unsigned int cpus = 1;
  if (threads && threads->multiThreadNumCPUs && threads->multiThreadNumCPUs(&cpus) != kOfxStatOK) cpus = 1;
  const unsigned int count = std::max(1u, std::min<unsigned int>(cpus, static_cast<unsigned>(height)));
  Bands bands{&window, &rows, {}, nullptr};
  if (!threads || count == 1 || threads->multiThread(run_band, count, &bands) != kOfxStatOK) {
    bands.error = nullptr;
    run_band(0, 1, &bands);
  }
  if (bands.error) std::rethrow_exception(bands.error);
}

mien::RowBands host_row_bands() {
  return [](int first, int end, const std::function<void(int, int)>& rows) {
    parallel_rows(OfxRectI{0, first, 1, end}, rows);
  };
}

}  // namespace mien::ofx
