// Cost of the pixel stages per frame (face raster, DIS background flow, MLS plan, remap and
// composite, and the whole edit of a frame), against the floor of reading and writing the
// same frame as a half-float EXR, measured in the same run. A rendered synthetic face on
// plates of a compositor's sizes: franck's 360 × 288 (face 110 px wide), 1920 × 1080 and
// 3840 × 2160 with the face 400 px wide, and 3840 × 2160 with it 1,000 px wide (issue 28):
//   pixel_stages_bench [--benchmark_filter=...]
// "Time" is wall time, "CPU" the process's CPU time over all its threads (OpenEXR's and
// OpenCV's included). Report: whole / (read + write), the goal being at most 1, and the UHD
// edit against the 1080p one with the same face, at most 1.2 (the cost follows the face).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "face_render.hpp"
#include "mien/model/model_file.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "test_support.hpp"

namespace {

using namespace mien;

struct Scene {
  test::FaceScene scene;
  FlowFaces faces;
  Image target, source, flow;
};

const FaceModel& model() {
  static const FaceModel instance = read_face_model(test::model_path("default").string());
  return instance;
}
const FlowTopology& topology() {
  static const FlowTopology instance(model());
  return instance;
}

Eigen::Matrix3Xd smile(double strength) {
  return model().shape(model().mix_expressions({{"mouthSmile_L", strength}, {"mouthSmile_R", strength}}),
                       model().mean_identity());
}

// Frame t shows smile 0.6 at 5° of yaw; the source frame j smile 0.3, frontal, 3 px to the
// side, so that every stage has work: the face flow, the background flow and the correction.
// The face is centred; `face_px` is about its width (the model's face is about 15 cm).
const Scene& scene(const benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const double face_px = static_cast<double>(state.range(2));
  static std::map<std::tuple<int, int, double>, std::unique_ptr<Scene>> scenes;
  auto& slot = scenes[{width, height, face_px}];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& s = *slot;
  s.scene.width = width;
  s.scene.height = height;
  Pose target = test::centred_pose(s.scene, 5), source = test::centred_pose(s.scene, 0);
  target.scale = source.scale = face_px / 15.0;
  source.translation.x() += 3;
  s.faces = {smile(0.3), source, smile(0.9), target};
  s.target = test::render_textured_face(model(), topology(), smile(0.6), target, s.scene);
  test::FaceScene shifted = s.scene;
  shifted.background_shift = 3;
  s.source = test::render_textured_face(model(), topology(), s.faces.source_shape, source, shifted);
  for (Image* image : {&s.target, &s.source}) image->file_pixel_type = PixelType::half;
  s.flow = s.target;
  s.flow.file_pixel_type = PixelType::float32;
  render_expression_flow(topology(), build_flow_mesh(topology(), s.faces), view_of(s.flow), s.flow.data_window);
  return s;
}

BlendFrame blend_frame(const Scene& s) { return {view_of(s.target), view_of(s.source), false, view_of(s.flow)}; }

void BM_BaselineExrReadWrite(benchmark::State& state) {
  const Scene& s = scene(state);
  const std::string path = (std::filesystem::temp_directory_path() / "mien-bench-stage.exr").string();
  for (auto _ : state) {
    write_image(path, s.target);
    benchmark::DoNotOptimize(read_image(path));
  }
  std::filesystem::remove(path);
}

void BM_FaceRaster(benchmark::State& state) {
  const Scene& s = scene(state);
  Image flow = s.flow;
  for (auto _ : state)
    render_expression_flow(topology(), build_flow_mesh(topology(), s.faces), view_of(flow), flow.data_window);
}

void BM_BackgroundFlowDis(benchmark::State& state) {
  const Scene& s = scene(state);
  BlendFrame frame = blend_frame(s);
  frame.same_frame = true;
  const Rect work = plan_boundary_blend(frame).work;
  for (auto _ : state)
    benchmark::DoNotOptimize(background_flow(view_of(s.target), view_of(s.source), work, DisPreset::medium));
}

void BM_PlanWithoutDis(benchmark::State& state) {  // distance, outline and the MLS field
  const Scene& s = scene(state);
  BlendFrame frame = blend_frame(s);
  frame.same_frame = true;
  for (auto _ : state) benchmark::DoNotOptimize(plan_boundary_blend(frame));
}

void BM_RemapAndComposite(benchmark::State& state) {
  const Scene& s = scene(state);
  const BlendFrame frame = blend_frame(s);
  const BlendPlan plan = plan_boundary_blend(frame);
  Image out = s.target;
  for (auto _ : state) render_boundary_blend(frame, plan, {}, view_of(out), out.data_window);
}

// Face raster + plan (with DIS) + render; the raster, the plan's MLS grid and correction, and
// the remap in row bands on `threads` threads (state.range(3)), as the nodes run them on a
// host's multithread suite; DIS (with OpenCV's own threads), the distances and the face's
// alignment on one. Pixels: the same at any count (BoundaryBlendTest,
// StageTest).
void BM_WholeEditOfAFrame(benchmark::State& state) {
  const Scene& s = scene(state);
  const int threads = static_cast<int>(state.range(3));
  const RowBands bands = threads > 1 ? test::threaded_row_bands(threads) : RowBands{};
  Image flow = s.flow, out = s.target;
  const Rect all = out.data_window;
  for (auto _ : state) {
    const FlowMesh mesh = build_flow_mesh(topology(), s.faces);
    run_in_row_bands(bands, all.y, all.y + all.height, [&](int y0, int y1) {
      render_expression_flow(topology(), mesh, view_of(flow), Rect{all.x, y0, all.width, y1 - y0});
    });
    const BlendFrame frame{view_of(s.target), view_of(s.source), false, view_of(flow)};
    const BlendPlan plan = plan_boundary_blend(frame, {}, bands);
    run_in_row_bands(bands, all.y, all.y + all.height, [&](int y0, int y1) {
      render_boundary_blend(frame, plan, {}, view_of(out), Rect{all.x, y0, all.width, y1 - y0});
    });
  }
}
BENCHMARK(BM_WholeEditOfAFrame)
    ->ArgNames({"w", "h", "face", "threads"})
    ->Args({360, 288, 110, 1})
    ->Args({1920, 1080, 400, 1})
    ->Args({1920, 1080, 400, 2})
    ->Args({3840, 2160, 400, 1})
    ->Args({3840, 2160, 1000, 1})
    ->Args({3840, 2160, 1000, 2})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Arguments: plate width, height, face width in pixels.
#define MIEN_AT_PLATE_SIZES(bench)   \
  BENCHMARK(bench)                   \
      ->ArgNames({"w", "h", "face"}) \
      ->Args({360, 288, 110})        \
      ->Args({1920, 1080, 400})      \
      ->Args({3840, 2160, 400})      \
      ->Args({3840, 2160, 1000})     \
      ->MeasureProcessCPUTime()      \
      ->UseRealTime()                \
      ->Unit(benchmark::kMillisecond)
MIEN_AT_PLATE_SIZES(BM_BaselineExrReadWrite);
MIEN_AT_PLATE_SIZES(BM_FaceRaster);
MIEN_AT_PLATE_SIZES(BM_BackgroundFlowDis);
MIEN_AT_PLATE_SIZES(BM_PlanWithoutDis);
MIEN_AT_PLATE_SIZES(BM_RemapAndComposite);

}  // namespace

BENCHMARK_MAIN();
