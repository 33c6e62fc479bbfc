// The joint fit's cost: frames per second of the fit at 5 iterations and to convergence, at
// T = 100, 1,000 and 10,000 on the default model or MIEN_FIT_BENCH_MODEL's (linear in T:
// time(10,000)/time(1,000) ≈ 10), the cost of each step per frame, and the banded expression
// solve against the dense TE × TE oracle.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <cstdlib>
#include <filesystem>

#include "mien/fit/banded_solver.hpp"
#include "mien/fit/fit.hpp"
#include "mien/model/model_file.hpp"
#include "synthetic_shot.hpp"

namespace {

// The default model, or the model file MIEN_FIT_BENCH_MODEL names: the speed of one model is
// stated as a ratio to another measured in the same session (docs/model.md, "What it costs").
const mien::FaceModel& model() {
  static const mien::FaceModel m = [] {
    if (const char* file = std::getenv("MIEN_FIT_BENCH_MODEL"); file && *file)
      return mien::read_face_model(file);
    const char* cache = std::getenv("MIEN_CACHE");
    return mien::read_face_model((std::filesystem::path(cache && *cache ? cache : MIEN_DATA_DIR) /
                                  "models/default.mienmodel")
                                     .string());
  }();
  return m;
}

void BM_JointFit(benchmark::State& state) {
  mien::test::SyntheticShotOptions options;
  options.frames = static_cast<int>(state.range(0));
  const auto shot = mien::test::make_synthetic_shot(model(), options);
  mien::FitOptions fit = mien::default_fit_options(mien::FitMethod::joint);
  fit.max_iterations = 5;
  fit.relative_tolerance = 0;
  std::map<std::string, double> step_seconds;
  for (auto _ : state) {
    const mien::FitResult result = mien::fit_shot(model(), shot.track, fit);
    step_seconds = result.step_seconds;
  }
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * options.frames, benchmark::Counter::kIsRate);
  for (const auto& [step, seconds] : step_seconds)
    state.counters[step + "_us_per_frame"] = 1e6 * seconds / options.frames;
}
BENCHMARK(BM_JointFit)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The whole fit as `mien fit` runs it: default options, until the relative decrease falls
// below the tolerance (iterations reported).
void BM_JointFitToConvergence(benchmark::State& state) {
  mien::test::SyntheticShotOptions options;
  options.frames = static_cast<int>(state.range(0));
  const auto shot = mien::test::make_synthetic_shot(model(), options);
  const mien::FitOptions fit = mien::default_fit_options(mien::FitMethod::joint);
  int iterations = 0;
  for (auto _ : state) iterations = mien::fit_shot(model(), shot.track, fit).iterations;
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * options.frames, benchmark::Counter::kIsRate);
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_JointFitToConvergence)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The expression step's system at the default model's E = 40 with λ's of the fit.
mien::BlockBandedMatrix expression_system(int frames) {
  mien::BlockBandedMatrix a(frames, 40, 2);
  for (int t = 0; t < frames; ++t) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(136, 40);
    a.block(t, t) = m.transpose() * m;
    a.add_identity(t, t, 1 + 6e6);
    if (t >= 1) a.add_identity(t, t - 1, -4e6);
    if (t >= 2) a.add_identity(t, t - 2, 1e6);
  }
  return a;
}

void BM_BandedSolve(benchmark::State& state) {
  const auto a = expression_system(static_cast<int>(state.range(0)));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(40 * state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(mien::solve_block_banded(a, b));
}
BENCHMARK(BM_BandedSolve)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

void BM_BaselineDenseSolve(benchmark::State& state) {
  const Eigen::MatrixXd a = expression_system(static_cast<int>(state.range(0))).dense();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  for (auto _ : state) benchmark::DoNotOptimize(Eigen::VectorXd(a.llt().solve(b)));
}
BENCHMARK(BM_BaselineDenseSolve)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
