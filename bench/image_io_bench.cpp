// Cost of reading and writing one franck EXR frame, as ratios to a baseline measured in
// the same run: reading the file's bytes, and writing as many bytes atomically.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "mien/base/atomic_file.hpp"
#include "mien/image/image.hpp"

namespace {

namespace fs = std::filesystem;

fs::path franck_frame() {
  const char* cache = std::getenv("MIEN_CACHE");
  return fs::path(cache && *cache ? cache : MIEN_DATA_DIR) / "footage/franck/franck.0001.exr";
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void BM_BaselineReadBytes(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(read_bytes(franck_frame()));
}
BENCHMARK(BM_BaselineReadBytes);

void BM_ReadExrFrame(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mien::read_image(franck_frame().string()));
}
BENCHMARK(BM_ReadExrFrame);

void BM_BaselineWriteBytesAtomic(benchmark::State& state) {
  const std::string bytes = read_bytes(franck_frame());
  const std::string out = (fs::temp_directory_path() / "mien-bench-bytes.exr").string();
  for (auto _ : state) mien::write_file_atomic(out, bytes);
  fs::remove(out);
}
BENCHMARK(BM_BaselineWriteBytesAtomic);

void BM_WriteExrFrame(benchmark::State& state) {
  const mien::Image frame = mien::read_image(franck_frame().string());
  const std::string out = (fs::temp_directory_path() / "mien-bench-frame.exr").string();
  for (auto _ : state) mien::write_image(out, frame);
  fs::remove(out);
}
BENCHMARK(BM_WriteExrFrame);

}  // namespace

BENCHMARK_MAIN();
