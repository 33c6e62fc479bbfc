// How long each of `mien edit`'s stages took: wall time and the process's CPU time (every
// thread; child processes such as ffmpeg not counted), printed after each stage and, at the
// end, as each stage's share of the whole (issue 28: "state each stage's share").
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace mien::cli {

class StageTimes {
 public:
  StageTimes();
  // Prints `name`'s heading, runs `stage` and prints what it took. A stage that throws stops
  // the edit with its own error.
  void run(const std::string& name, const std::function<void()>& stage);
  // One line per stage (in the order run) with its share of the wall time, and the total.
  void print_summary() const;

 private:
  struct Entry {
    std::string name;
    double wall_seconds = 0, cpu_seconds = 0;
  };
  std::vector<Entry> entries_;
  std::chrono::steady_clock::time_point start_;
  double start_cpu_ = 0;
};

}  // namespace mien::cli
