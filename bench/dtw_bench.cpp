// DTW of a target onto a source sequence of 40-dimensional expressions (the default model's
// E): a 10% Sakoe–Chiba band against the full O(T²) program (band = T), T = 1,000 and 10,000,
// at step and hold limits 2 and 2 (the figures of docs/retime.md were measured so), and the 10%
// band at the retime defaults (step 6, hold 11), which cost more per cell.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mien/edit/dtw.hpp"

namespace {

std::vector<Eigen::VectorXd> smooth_sequence(int length, double phase) {
  std::vector<Eigen::VectorXd> sequence;
  for (int t = 0; t < length; ++t) {
    Eigen::VectorXd v(40);
    for (int i = 0; i < 40; ++i) v(i) = std::sin(0.01 * t * (1 + i % 7) + phase + i);
    sequence.push_back(v);
  }
  return sequence;
}

void run(benchmark::State& state, int band, bool defaults = false) {
  const int length = static_cast<int>(state.range(0));
  const auto source = smooth_sequence(length, 0.0), target = smooth_sequence(length, 0.3);
  mien::DtwOptions options;
  options.band = band;
  if (!defaults) options.max_step = options.max_hold = 2;
  for (auto _ : state) benchmark::DoNotOptimize(mien::dynamic_time_warp(target, source, options));
}

void BM_DtwBand10Percent(benchmark::State& state) {
  run(state, static_cast<int>(state.range(0) / 10));
}
void BM_BaselineDtwFull(benchmark::State& state) { run(state, static_cast<int>(state.range(0))); }
void BM_DtwBand10PercentDefaultLimits(benchmark::State& state) {
  run(state, static_cast<int>(state.range(0) / 10), true);
}
BENCHMARK(BM_DtwBand10Percent)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DtwBand10PercentDefaultLimits)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BaselineDtwFull)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
