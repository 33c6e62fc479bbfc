// The default face model: loading it against reading its bytes, and evaluating only the
// landmark rows and the two contractions of the fitter against building the full mesh.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "mien/model/face_model.hpp"
#include "mien/model/model_file.hpp"

namespace {

namespace fs = std::filesystem;

fs::path model_file() {
  const char* cache = std::getenv("MIEN_CACHE");
  return fs::path(cache && *cache ? cache : MIEN_DATA_DIR) / "models/default.mienmodel";
}

const mien::FaceModel& model() {
  static const mien::FaceModel loaded = mien::read_face_model(model_file().string());
  return loaded;
}

void BM_BaselineReadModelBytes(benchmark::State& state) {
  for (auto _ : state) {
    std::ifstream in(model_file(), std::ios::binary | std::ios::ate);
    std::string bytes(static_cast<size_t>(in.tellg()), '\0');
    in.seekg(0);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    benchmark::DoNotOptimize(bytes);
  }
}
BENCHMARK(BM_BaselineReadModelBytes)->Unit(benchmark::kMillisecond);

void BM_LoadModel(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mien::read_face_model(model_file().string()));
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond);

void BM_BaselineFullShape(benchmark::State& state) {
  const auto& m = model();
  for (auto _ : state) benchmark::DoNotOptimize(m.shape(m.neutral_expression(), m.mean_identity()));
}
BENCHMARK(BM_BaselineFullShape)->Unit(benchmark::kMicrosecond);

void BM_LandmarkRows(benchmark::State& state) {
  const auto& m = model();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        m.vertices(m.neutral_expression(), m.mean_identity(), m.landmarks_ibug68()));
}
BENCHMARK(BM_LandmarkRows)->Unit(benchmark::kMicrosecond);

void BM_ExpressionBasisAtLandmarks(benchmark::State& state) {
  const auto& m = model();
  for (auto _ : state)
    benchmark::DoNotOptimize(m.expression_basis(m.mean_identity(), m.landmarks_ibug68()));
}
BENCHMARK(BM_ExpressionBasisAtLandmarks)->Unit(benchmark::kMicrosecond);

void BM_IdentityBasisAtLandmarks(benchmark::State& state) {
  const auto& m = model();
  for (auto _ : state)
    benchmark::DoNotOptimize(m.identity_basis(m.neutral_expression(), m.landmarks_ibug68()));
}
BENCHMARK(BM_IdentityBasisAtLandmarks)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
