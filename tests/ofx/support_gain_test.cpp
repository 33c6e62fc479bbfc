// The support layer through the real ABI: org.mien.test.Gain (tests/ofx/support_gain_plugin.cpp)
// rendered by mien-render. Threads and render scale must not change the pixels (beyond the
// stated tolerance for scale), and whatever it throws must come back as the host's error
// for that frame, the other frames still rendering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "mien/image/frame_sequence.hpp"
#include "render_fixture.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace mien::test {
namespace {

using nlohmann::json;

const Rect kDisplay{0, 0, 16, 10};

std::string gain_graph(const fs::path& dir, const std::string& in, const std::string& out,
                       const std::string& frames, json params) {
  return write_graph(dir / (fs::path(out).parent_path().filename().string() + ".json"), frames,
                     {{{"name", "plate"}, {"read", in}},
                      {{"name", "gain"}, {"plugin", "org.mien.test.Gain"}, {"inputs", {{"Source", "plate"}}},
                       {"params", params}},
                      {{"name", "inv"}, {"plugin", "org.mien.test.Invert"}, {"inputs", {{"Source", "gain"}}}},
                      {{"name", "out"}, {"write", out}, {"input", "inv"}}});
}

void expect_same_pixels(const std::string& a, const std::string& b, int frame) {
  const Image x = read_frame(a, frame);
  const Image y = read_frame(b, frame);
  ASSERT_EQ(x.data_window, y.data_window);
  ASSERT_EQ(x.pixels.size(), y.pixels.size());
  EXPECT_EQ(std::memcmp(x.pixels.data(), y.pixels.data(), x.pixels.size() * sizeof(float)), 0)
      << "frame " << frame;
}

TEST(SupportGain, ListedWithItsParameters) {
  const RunResult run = run_render({"--list"});
  ASSERT_EQ(run.status, 0) << run.errors;
  EXPECT_NE(run.output.find("org.mien.test.Gain 1.0"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("param throw_kind: OfxParamTypeChoice = 0 {mien::Error, std::bad_alloc, "
                            "std::runtime_error}"),
            std::string::npos)
      << run.output;
}

// Two chained plug-ins (Gain, then the C-API Invert) at 4 threads equal the 1-thread render.
TEST(SupportGain, FourThreadsRenderTheSamePixelsAsOne) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 8, kDisplay);
  const std::string one = (dir / "one" / "f.####.exr").string();
  const std::string four = (dir / "four" / "f.####.exr").string();
  const json params = {{"gain", {{"keys", {{1, 0.5}, {8, 2.0}}}}}};
  RunResult run = run_render({gain_graph(dir.path(), in, one, "1-8", params), "--threads", "1"});
  ASSERT_EQ(run.status, 0) << run.errors;
  run = run_render({gain_graph(dir.path(), in, four, "1-8", params), "--threads", "4"});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (int frame = 1; frame <= 8; ++frame) expect_same_pixels(one, four, frame);
  // And the values are the gain's: 1 - gain(t) x value, gain 0.5 at frame 1.
  const Image first = read_frame(one, 1);
  EXPECT_FLOAT_EQ(first.at(3, 2, 0), 1.0f - 0.5f * fixture_value(3, 2, 0, 1));
  EXPECT_FLOAT_EQ(first.at(3, 2, 3), fixture_value(3, 2, 3, 1));
}

// Render scale 0.5 equals the full render box-filtered by 2, to 1e-6: the gain is linear, so
// only float rounding of the products and averages differs.
TEST(SupportGain, HalfRenderScaleMatchesTheDownscaledFullRender) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 2, kDisplay);
  const std::string full = (dir / "full" / "f.####.exr").string();
  const std::string half = (dir / "half" / "f.####.exr").string();
  const json params = {{"gain", 1.7}};
  ASSERT_EQ(run_render({gain_graph(dir.path(), in, full, "1-2", params)}).status, 0);
  const RunResult run = run_render({gain_graph(dir.path(), in, half, "1-2", params), "--proxy", "0.5"});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (int frame = 1; frame <= 2; ++frame) {
    const Image f = read_frame(full, frame);
    const Image h = read_frame(half, frame);
    ASSERT_EQ(h.display_window, (Rect{0, 0, 8, 5}));
    ASSERT_EQ(h.data_window, (Rect{0, 0, 8, 5}));
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 4; ++c) {
          const double box = (f.at(2 * x, 2 * y, c) + f.at(2 * x + 1, 2 * y, c) +
                              f.at(2 * x, 2 * y + 1, c) + f.at(2 * x + 1, 2 * y + 1, c)) / 4.0;
          ASSERT_NEAR(h.at(x, y, c), box, 1e-6) << frame << ": " << x << "," << y << "," << c;
        }
  }
}

// The Analyse button, pressed by the graph before rendering: the plug-in fetches every frame
// of its Source in the instance-changed action and writes the peak it measured into a
// parameter, which the render then divides by.
TEST(SupportGain, AnalyseMeasuresTheWholeClipBeforeRendering) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay);
  const std::string out = (dir / "analysed" / "f.####.exr").string();
  json graph = {{{"name", "plate"}, {"read", in}},
                {{"name", "gain"}, {"plugin", "org.mien.test.Gain"}, {"inputs", {{"Source", "plate"}}},
                 {"params", {{"gain", 0.5}}}, {"press", {"analyse"}}},
                {{"name", "out"}, {"write", out}, {"input", "gain"}}};
  // Only frame 2 is rendered (a farm chunk): the analysis still covers frames 1-3.
  const RunResult run = run_render({write_graph(dir / "a.json", "1-3", graph), "--frames", "2"});
  ASSERT_EQ(run.status, 0) << run.errors;
  float peak = 0.0f;
  for (int frame = 1; frame <= 3; ++frame)
    for (int y = 0; y < kDisplay.height; ++y)
      for (int x = 0; x < kDisplay.width; ++x) peak = std::max(peak, fixture_value(x, y, 0, frame));
  const Image image = read_frame(out, 2);
  for (int y = 0; y < kDisplay.height; ++y)
    for (int x = 0; x < kDisplay.width; ++x) {
      ASSERT_FLOAT_EQ(image.at(x, y, 0), 0.5f * fixture_value(x, y, 0, 2) / peak);
      ASSERT_FLOAT_EQ(image.at(x, y, 3), fixture_value(x, y, 3, 2));
    }
  // A button the plug-in does not have is an error naming it.
  graph[1]["press"] = {"analyze"};
  const RunResult wrong = run_render({write_graph(dir / "b.json", "1-3", graph)});
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.errors.find("\"press\": 'analyze' is not a push button"), std::string::npos) << wrong.errors;
}

struct Thrown {
  const char* kind;
  const char* message;  // what the host must report for frame 2
};

TEST(SupportGain, ExceptionsBecomePersistentMessagesAndTheHostGoesOn) {
  const Thrown cases[] = {
      {"mien::Error", "frame 2: node 'gain' (org.mien.test.Gain 1.0): render failed: frame 2: gain: "
                      "deliberate mien::Error"},
      {"std::bad_alloc", "node 'gain' (org.mien.test.Gain 1.0): render failed: out of memory "
                         "(kOfxStatErrMemory)"},
      {"std::runtime_error", "node 'gain' (org.mien.test.Gain 1.0): render failed: deliberate "
                             "std::runtime_error"},
  };
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay);
  for (const auto& c : cases) {
    const std::string out = (dir / c.kind / "f.####.exr").string();
    const std::string graph = gain_graph(dir.path(), in, out, "1-3",
                                         {{"throw_at_frame", 2}, {"throw_kind", c.kind}});
    const RunResult run = run_render({graph, "--keep-going", "--threads", "2"});
    EXPECT_EQ(run.status, 1) << c.kind;  // an error exit, not a crash
    EXPECT_NE(run.errors.find(c.message), std::string::npos) << c.kind << ": " << run.errors;
    const FrameSequence sequence(out);
    EXPECT_TRUE(fs::exists(sequence.path(1))) << c.kind;
    EXPECT_FALSE(fs::exists(sequence.path(2))) << c.kind;
    EXPECT_TRUE(fs::exists(sequence.path(3))) << c.kind;
  }
}

}  // namespace
}  // namespace mien::test
