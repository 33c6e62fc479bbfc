// Results computed once per frame and shared by the frame's tiles: a host that renders a
// frame in tiles (or renders it again) calls render once per tile, and a whole-frame
// computation (the blend's background flow and MLS correction) should run once. Keyed by
// a text that must name everything the result depends on (frame, render scale, parameters,
// the inputs' unique image identifiers); the last `capacity` results are kept. Thread safe;
// two tiles of a frame that start at once may both compute (the second result is dropped).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace mien {

template <typename T>
class FrameCache {
 public:
  explicit FrameCache(size_t capacity) : capacity_(capacity) {}

  std::shared_ptr<const T> get(const std::string& key, const std::function<T()>& compute) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [k, value] : entries_)
        if (k == key) return value;
    }
    auto value = std::make_shared<const T>(compute());  // outside the lock: other frames go on
    const std::lock_guard<std::mutex> lock(mutex_);
    ++computed_;
    for (const auto& [k, existing] : entries_)
      if (k == key) return existing;
    entries_.emplace_back(key, value);
    if (entries_.size() > capacity_) entries_.pop_front();
    return value;
  }

  size_t capacity() const { return capacity_; }

  // How many times `compute` ran (for tests and diagnostics).
  int computed() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return computed_;
  }

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<std::pair<std::string, std::shared_ptr<const T>>> entries_;
  int computed_ = 0;
};

}  // namespace mien
