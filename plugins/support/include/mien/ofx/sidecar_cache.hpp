// A sidecar file named by a parameter (a string parameter in file-path mode), loaded once
// per content and shared by the instance's concurrent renders. The cache is keyed by the
// path and the file's CRC-32: an edited or replaced file is loaded again, an unchanged one
// is not. The size and modification time are checked first, so the CRC is only computed
// when they changed. One lock per cache; the loader runs under it, once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/ofx/params.hpp"

namespace mien::ofx {

// Declares the parameter: a file path that must exist.
PropertySet define_sidecar_param(const ParamDefiner& params, const char* name,
                                 const std::string& label, const std::string& hint = "");

template <typename T>
class SidecarCache {
 public:
  using Loader = std::function<T(const std::string& path)>;
  explicit SidecarCache(Loader loader) : loader_(std::move(loader)) {}

  // The loaded content of `path`; throws mien::Error naming the file when it cannot be read
  // (and whatever the loader throws for a bad one).
  std::shared_ptr<const T> get(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::error_code error;
    const auto size = std::filesystem::file_size(path, error);
    if (error) throw Error({path, std::nullopt, ""}, "cannot read the sidecar: " + error.message());
    const auto time = std::filesystem::last_write_time(path, error);
    if (value_ && path == path_ && size == size_ && time == time_) return value_;
    const uint32_t checksum = crc32_of_file(path);
    if (!value_ || path != path_ || checksum != checksum_) {
      value_ = std::make_shared<const T>(loader_(path));
      ++loads_;
    }
    path_ = path;
    checksum_ = checksum;
    size_ = size;
    time_ = time;
    return value_;
  }

  // How many times the loader ran (for tests and diagnostics).
  int loads() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loads_;
  }

 private:
  Loader loader_;
  mutable std::mutex mutex_;
  std::string path_;
  uint32_t checksum_ = 0;
  std::uintmax_t size_ = 0;
  std::filesystem::file_time_type time_{};
  std::shared_ptr<const T> value_;
  int loads_ = 0;
};

}  // namespace mien::ofx
