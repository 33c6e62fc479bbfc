// A progress bar on stderr: frames done, frames per second, time left. Redrawn in place
// on a terminal, one line per 10% otherwise (farm logs).
#pragma once

#include <chrono>
#include <string>

namespace mien::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  void update(int done, int total);
  void finish();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool terminal_;
  int last_decile_ = -1;
};

}  // namespace mien::cli
