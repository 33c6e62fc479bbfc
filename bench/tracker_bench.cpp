// Landmark tracking cost per frame at 360×288 (franck) and 1920×1080 (franck scaled up
// 3.75× into a 1080p frame), tracking versus detecting on every frame (the baseline).
// Frames are decoded before timing: this is the tracker's cost, not the EXR reader's.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "mien/image/frame_sequence.hpp"
#include "mien/track/landmark_tracker.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<mien::Image> franck_frames(int count) {
  const char* cache = std::getenv("MIEN_CACHE");
  const mien::FrameSequence franck(
      (fs::path(cache && *cache ? cache : MIEN_DATA_DIR) / "footage/franck/franck.####.exr")
          .string());
  std::vector<mien::Image> frames;
  for (int f = 1; f <= count; ++f) frames.push_back(mien::read_image(franck.path(f)));
  return frames;
}

// Bilinear upscale into the middle of a 1920×1080 frame (grey around it).
mien::Image to_1080p(const mien::Image& small) {
  mien::Image big;
  big.data_window = big.display_window = {0, 0, 1920, 1080};
  big.channels = small.channels;
  big.file_pixel_type = small.file_pixel_type;
  big.pixels.assign(big.value_count(), 0.18f);
  const double scale = 1080.0 / small.data_window.height;
  const int width = static_cast<int>(small.data_window.width * scale), left = (1920 - width) / 2;
  for (int y = 0; y < 1080; ++y)
    for (int x = 0; x < width; ++x) {
      const double sx = std::min((x + 0.5) / scale - 0.5, small.data_window.width - 1.001);
      const double sy = std::min((y + 0.5) / scale - 0.5, small.data_window.height - 1.001);
      const int x0 = std::max(0, static_cast<int>(sx)), y0 = std::max(0, static_cast<int>(sy));
      const double fx = std::clamp(sx - x0, 0.0, 1.0), fy = std::clamp(sy - y0, 0.0, 1.0);
      for (int c = 0; c < small.channel_count(); ++c)
        big.at(left + x, y, c) = static_cast<float>(
            (1 - fy) * ((1 - fx) * small.at(x0, y0, c) + fx * small.at(x0 + 1, y0, c)) +
            fy * ((1 - fx) * small.at(x0, y0 + 1, c) + fx * small.at(x0 + 1, y0 + 1, c)));
    }
  return big;
}

void run(benchmark::State& state, const std::vector<mien::Image>& frames, bool detect_every_frame) {
  mien::TrackerOptions options;
  options.detect_every_frame = detect_every_frame;
  mien::LandmarkTracker tracker(options);
  tracker.track(frames[0], 0);  // the first detection is not part of the steady state
  size_t i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(frames[i % frames.size()], static_cast<int>(i)));
    ++i;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

const std::vector<mien::Image>& small_frames() {
  static const auto frames = franck_frames(50);
  return frames;
}
const std::vector<mien::Image>& hd_frames() {
  static const auto frames = [] {
    std::vector<mien::Image> big;
    for (int f = 0; f < 10; ++f) big.push_back(to_1080p(small_frames()[f]));
    return big;
  }();
  return frames;
}

void BM_Baseline360DetectEveryFrame(benchmark::State& s) { run(s, small_frames(), true); }
void BM_Track360(benchmark::State& s) { run(s, small_frames(), false); }
void BM_Baseline1080DetectEveryFrame(benchmark::State& s) { run(s, hd_frames(), true); }
void BM_Track1080(benchmark::State& s) { run(s, hd_frames(), false); }
BENCHMARK(BM_Baseline360DetectEveryFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Track360)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline1080DetectEveryFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Track1080)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
