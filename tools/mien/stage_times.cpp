#include "stage_times.hpp"

#include <sys/resource.h>

#include <cstdio>

namespace mien::cli {
namespace {

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

StageTimes::StageTimes()
    : start_(std::chrono::steady_clock::now()), start_cpu_(process_cpu_seconds()) {}

void StageTimes::run(const std::string& name, const std::function<void()>& stage) {
  std::printf("== %s\n", name.c_str());
  std::fflush(stdout);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  stage();
  const Entry entry{name, seconds_since(wall_start), process_cpu_seconds() - cpu_start};
  entries_.push_back(entry);
  std::printf("   %s: %.1f s (CPU %.1f s)\n", name.c_str(), entry.wall_seconds, entry.cpu_seconds);
  std::fflush(stdout);
}

void StageTimes::print_summary() const {
  const double wall = seconds_since(start_), cpu = process_cpu_seconds() - start_cpu_;
  std::printf("time: %.1f s (CPU %.1f s)", wall, cpu);
  const char* separator = ": ";
  for (const Entry& entry : entries_) {
    std::printf("%s%s %.0f %%", separator, entry.name.c_str(),
                wall > 0 ? 100 * entry.wall_seconds / wall : 0.0);
    separator = ", ";
  }
  std::printf("\n");
}

}  // namespace mien::cli
