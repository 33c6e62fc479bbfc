// Cost of the pixel stages per frame (face raster, DIS background flow, MLS plan, remap and
// composite, and the whole edit of a frame), against the floor of reading and writing the
// same frame as a half-float EXR, measured in the same run. A rendered synthetic face at
// 1920 × 1080 (face about 500 px wide) and at franck's 360 × 288 (about 110 px):
//   pixel_stages_bench [--benchmark_filter=...]
// Report: whole / (read + write), the goal being at most 2 (docs/blend.md).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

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
const Scene& scene(int width) {
  static std::map<int, std::unique_ptr<Scene>> scenes;
  auto& slot = scenes[width];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& s = *slot;
  s.scene.width = width;
  s.scene.height = width == 1920 ? 1080 : 288;
  const double face_px = width == 1920 ? 500 : 110;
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
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const std::string path = (std::filesystem::temp_directory_path() / "mien-bench-stage.exr").string();
  for (auto _ : state) {
    write_image(path, s.target);
    benchmark::DoNotOptimize(read_image(path));
  }
  std::filesystem::remove(path);
}

void BM_FaceRaster(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  Image flow = s.flow;
  for (auto _ : state)
    render_expression_flow(topology(), build_flow_mesh(topology(), s.faces), view_of(flow), flow.data_window);
}

void BM_BackgroundFlowDis(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  BlendFrame frame = blend_frame(s);
  frame.same_frame = true;
  const Rect work = plan_boundary_blend(frame).work;
  for (auto _ : state)
    benchmark::DoNotOptimize(background_flow(view_of(s.target), view_of(s.source), work, DisPreset::medium));
}

void BM_PlanWithoutDis(benchmark::State& state) {  // distance, outline and the MLS field
  const Scene& s = scene(static_cast<int>(state.range(0)));
  BlendFrame frame = blend_frame(s);
  frame.same_frame = true;
  for (auto _ : state) benchmark::DoNotOptimize(plan_boundary_blend(frame));
}

void BM_RemapAndComposite(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const BlendFrame frame = blend_frame(s);
  const BlendPlan plan = plan_boundary_blend(frame);
  Image out = s.target;
  for (auto _ : state) render_boundary_blend(frame, plan, {}, view_of(out), out.data_window);
}

void BM_WholeEditOfAFrame(benchmark::State& state) {  // face raster + plan (with DIS) + render
  const Scene& s = scene(static_cast<int>(state.range(0)));
  Image flow = s.flow, out = s.target;
  for (auto _ : state) {
    render_expression_flow(topology(), build_flow_mesh(topology(), s.faces), view_of(flow), flow.data_window);
    boundary_blend({view_of(s.target), view_of(s.source), false, view_of(flow)}, {}, view_of(out), out.data_window);
  }
}

#define MIEN_AT_BOTH_SIZES(bench) BENCHMARK(bench)->Arg(1920)->Arg(360)->Unit(benchmark::kMillisecond)
MIEN_AT_BOTH_SIZES(BM_BaselineExrReadWrite);
MIEN_AT_BOTH_SIZES(BM_FaceRaster);
MIEN_AT_BOTH_SIZES(BM_BackgroundFlowDis);
MIEN_AT_BOTH_SIZES(BM_PlanWithoutDis);
MIEN_AT_BOTH_SIZES(BM_RemapAndComposite);
MIEN_AT_BOTH_SIZES(BM_WholeEditOfAFrame);

}  // namespace

BENCHMARK_MAIN();
