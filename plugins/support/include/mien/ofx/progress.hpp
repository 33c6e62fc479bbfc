// A progress bar on the host for the life of this object (V2 suite, else V1, else none).
#pragma once

#include <string>

namespace mien::ofx {

class Progress {
 public:
  Progress(void* instance, const std::string& label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // `fraction` in [0, 1]; false when the user asked to stop.
  bool update(double fraction);

 private:
  void* instance_;
  bool started_ = false;
};

}  // namespace mien::ofx
