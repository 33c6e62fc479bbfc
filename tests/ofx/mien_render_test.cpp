// mien-render against the C-API test plug-ins (tests/ofx/c_api_test_plugins.cpp): every
// output pixel checked against what the effect is specified to compute.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <tuple>

#include "mien/image/frame_sequence.hpp"
#include "render_fixture.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace mien::test {
namespace {

using nlohmann::json;

const Rect kDisplay{0, 0, 8, 6};

json read_node(const std::string& name, const std::string& pattern) {
  return {{"name", name}, {"read", pattern}};
}
json write_node(const std::string& name, const std::string& pattern, const std::string& input) {
  return {{"name", name}, {"write", pattern}, {"input", input}};
}
json effect_node(const std::string& name, const std::string& plugin, json inputs, json params = json::object()) {
  return {{"name", name}, {"plugin", plugin}, {"inputs", inputs}, {"params", params}};
}

TEST(MienRender, ListShowsTheTestPlugins) {
  const RunResult run = run_render({"--list"});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (const char* id : {"org.mien.test.Invert 1.0", "org.mien.test.TemporalMix 1.0",
                         "org.mien.test.Fail 1.0", "org.mien.test.FullScaleOnly 1.0"})
    EXPECT_NE(run.output.find(id), std::string::npos) << id << "\n" << run.output;
  EXPECT_NE(run.output.find("clip B (temporal)"), std::string::npos);
  EXPECT_NE(run.output.find("param mix: OfxParamTypeDouble = 0.5"), std::string::npos);
}

// A bundle found through --plugin-path alone, with no Info.plist and a binary named unlike
// its bundle, is loaded all the same.
TEST(MienRender, LoadsBundlesWithoutInfoPlistFromThePluginPath) {
  TempDir dir;
  const fs::path source = fs::path(MIEN_OFX_PLUGIN_DIR) / "MienTestEffects.ofx.bundle" / "Contents" /
                          "Linux-x86-64" / "MienTestEffects.ofx";
  const fs::path bundle = dir / "Copied.ofx.bundle" / "Contents" / "Linux-x86-64";
  fs::create_directories(bundle);
  fs::copy_file(source, bundle / "MienTestEffects.ofx");
  const RunResult run = run_render({"--list", "--plugin-path", dir.path().string()}, "");
  ASSERT_EQ(run.status, 0) << run.errors;
  EXPECT_NE(run.output.find("org.mien.test.Invert 1.0  (" + (dir / "Copied.ofx.bundle").string() + ")"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("org.mien.test.Gain"), std::string::npos);  // only that path
}

// The data window does not start at the display window's corner, so a wrong y flip or a
// lost offset shows.
// Pixels twice as wide as high: canonical x is twice the pixel x, and the output keeps the
// aspect.
TEST(MienRender, InvertIsExactOnAnOffsetDataWindowWithAPixelAspect) {
  TempDir dir;
  const Rect data{2, 1, 5, 3};
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay, data, 2.0f);
  const std::string out = (dir / "inverted.####.exr").string();
  const std::string graph = write_graph(dir / "g.json", "1-3",
                                        {read_node("plate", in),
                                         effect_node("inv", "org.mien.test.Invert", {{"Source", "plate"}}),
                                         write_node("out", out, "inv")});
  const RunResult run = run_render({graph});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (int frame = 1; frame <= 3; ++frame) {
    const Image image = read_frame(out, frame);
    EXPECT_EQ(image.display_window, kDisplay);
    EXPECT_EQ(image.data_window, data);
    EXPECT_EQ(image.pixel_aspect, 2.0f);
    ASSERT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
    for (int y = 0; y < data.height; ++y)
      for (int x = 0; x < data.width; ++x) {
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(image.at(x, y, c), 1.0f - fixture_value(x, y, c, frame)) << x << "," << y << "," << c;
        ASSERT_EQ(image.at(x, y, 3), fixture_value(x, y, 3, frame));
      }
  }
}

// General context, two inputs, a temporal fetch of B at t - 1 (B(t) at the first frame),
// and an animated parameter: mix keyed 0.25 at frame 1 and 0.75 at frame 3.
TEST(MienRender, TemporalMixFetchesThePreviousFrameOfB) {
  TempDir dir;
  const std::string a = write_fixture(dir / "a", "a", 1, 3, kDisplay);
  const std::string b_pattern = write_fixture(dir / "b", "b", 1, 3, kDisplay);
  const std::string out = (dir / "mix.####.exr").string();
  json params = {{"mix", {{"keys", {{1, 0.25}, {3, 0.75}}}}}};
  const std::string graph = write_graph(
      dir / "g.json", "1-3",
      {read_node("a", a), read_node("b", b_pattern),
       effect_node("mix", "org.mien.test.TemporalMix", {{"A", "a"}, {"B", "b"}}, params),
       write_node("out", out, "mix")});
  const RunResult run = run_render({graph});
  ASSERT_EQ(run.status, 0) << run.errors;
  const float mixes[] = {0.25f, 0.5f, 0.75f};
  for (int frame = 1; frame <= 3; ++frame) {
    const Image image = read_frame(out, frame);
    const float mix = mixes[frame - 1];
    const int b_frame = frame == 1 ? 1 : frame - 1;
    for (int y = 0; y < kDisplay.height; ++y)
      for (int x = 0; x < kDisplay.width; ++x)
        for (int c = 0; c < 4; ++c) {
          const float expected = (1.0f - mix) * fixture_value(x, y, c, frame) +
                                 mix * fixture_value(x, y, c, b_frame);
          ASSERT_EQ(image.at(x, y, c), expected) << "frame " << frame << " " << x << "," << y << "," << c;
        }
  }
}

TEST(MienRender, APersistentMessageFailsTheFrameWithNodeFrameAndMessage) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  const std::string graph = write_graph(
      dir / "g.json", "1-3",
      {read_node("plate", in),
       effect_node("broken", "org.mien.test.Fail", {{"Source", "plate"}}, {{"fail_frame", 2}}),
       write_node("out", out, "broken")});
  const RunResult run = run_render({graph, "--keep-going"});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.errors.find("frame 2: node 'broken' (org.mien.test.Fail 1.0): render failed: "
                            "deliberate failure at frame 2"),
            std::string::npos)
      << run.errors;
  const FrameSequence sequence(out);
  EXPECT_TRUE(fs::exists(sequence.path(1)));
  EXPECT_FALSE(fs::exists(sequence.path(2)));  // no partial output frame
  EXPECT_TRUE(fs::exists(sequence.path(3)));   // --keep-going went on
  // Only regular files of the sequence: no temporary left behind.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    files += entry.path().filename().string().rfind("out.", 0) == 0;
  EXPECT_EQ(files, 2);
}

// A plug-in without multi-resolution support renders at full size, then the host scales.
// It also declares sequential rendering: one thread, whatever --threads says.
TEST(MienRender, ProxyRendersFullScaleOnlyPluginsAtFullSizeAndScales) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 1, kDisplay);
  const std::string out = (dir / "half.####.exr").string();
  const std::string graph = write_graph(
      dir / "g.json", "1",
      {read_node("plate", in), effect_node("twice", "org.mien.test.FullScaleOnly", {{"Source", "plate"}}),
       write_node("out", out, "twice")});
  const RunResult run = run_render({graph, "--proxy", "0.5", "--threads", "4"});
  ASSERT_EQ(run.status, 0) << run.errors;
  // It also asks for sequential rendering, which overrides --threads.
  EXPECT_NE(run.errors.find("a plug-in needs sequential rendering: 1 thread"), std::string::npos)
      << run.errors;
  const Image image = read_frame(out, 1);
  EXPECT_EQ(image.display_window, (Rect{0, 0, 4, 3}));
  ASSERT_EQ(image.data_window, (Rect{0, 0, 4, 3}));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) sum += 2.0f * fixture_value(2 * x + dx, 2 * y + dy, c, 1);
        EXPECT_NEAR(image.at(x, y, c), sum / 4, 1e-6) << x << "," << y << "," << c;
      }
}

// A farm chunk's frames are the whole render's, byte for byte, across a temporal node.
TEST(MienRender, ThreeChunksEqualTheWholeRender) {
  TempDir dir;
  const std::string a = write_fixture(dir / "a", "a", 1, 9, kDisplay);
  auto graph_to = [&](const std::string& out) {
    return write_graph(dir / (out + ".json"), "1-9",
                       {read_node("a", a), effect_node("inv", "org.mien.test.Invert", {{"Source", "a"}}),
                        effect_node("mix", "org.mien.test.TemporalMix", {{"A", "a"}, {"B", "inv"}}),
                        write_node("out", (dir / out / "f.####.exr").string(), "mix")});
  };
  const std::string whole = graph_to("whole");
  const std::string chunks = graph_to("chunks");
  const RunResult whole_run = run_render({whole, "--threads", "2"});
  ASSERT_EQ(whole_run.status, 0) << whole_run.errors;
  for (const char* chunk : {"1-3", "4-6", "7-9"}) {
    const RunResult run = run_render({chunks, "--frames", chunk});
    ASSERT_EQ(run.status, 0) << run.errors;
  }
  // Pixels compared bit for bit (the files' bytes differ only in their capture date).
  for (int frame = 1; frame <= 9; ++frame) {
    const Image w = read_frame((dir / "whole" / "f.####.exr").string(), frame);
    const Image c = read_frame((dir / "chunks" / "f.####.exr").string(), frame);
    EXPECT_EQ(w.data_window, c.data_window);
    EXPECT_EQ(w.display_window, c.display_window);
    EXPECT_EQ(w.channels, c.channels);
    ASSERT_EQ(w.pixels.size(), c.pixels.size());
    EXPECT_EQ(std::memcmp(w.pixels.data(), c.pixels.data(), w.pixels.size() * sizeof(float)), 0)
        << "frame " << frame;
  }
}

// One parameter of each type, set from the graph (a 2D value animated), read back through
// the variadic get calls: the output colour is their sum, exact in float.
TEST(MienRender, ParameterValuesOfEveryTypeReachThePlugin) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay);
  const std::string out = (dir / "params.####.exr").string();
  const json params = {{"colour", {0.5, 0.25, 0.125, 1.0}},
                       {"offset", {{"keys", {{1, {0.0, 0.0}}, {3, {1.0, 2.0}}}}}},
                       {"counts", {1, 2, 3}},
                       {"flag", true},
                       {"mode", "two"},
                       {"label", "abc"},
                       {"file", "/no/such/file.json"}};
  const std::string graph = write_graph(
      dir / "g.json", "1-3",
      {read_node("plate", in), effect_node("p", "org.mien.test.Params", {{"Source", "plate"}}, params),
       write_node("out", out, "p")});
  const RunResult run = run_render({graph, "--frames", "2"});
  ASSERT_EQ(run.status, 0) << run.errors;
  const Image image = read_frame(out, 2);
  // Frame 2: offset (0.5, 1). R = 0.5 + 0.5, G = 0.25 + 1 + 2, B = 0.125 + 1 + 2, A = 1 + 3.
  EXPECT_EQ(image.at(4, 3, 0), 1.0f);
  EXPECT_EQ(image.at(4, 3, 1), 3.25f);
  EXPECT_EQ(image.at(4, 3, 2), 3.125f);
  EXPECT_EQ(image.at(4, 3, 3), 4.0f);
  // Values that do not fit their parameter are refused with the parameter's name.
  for (const auto& [name, value, message] :
       std::vector<std::tuple<std::string, json, std::string>>{
           {"colour", json{1, 2}, "parameter 'colour': expects 4 numbers"},
           {"mode", "three", "parameter 'mode': no option 'three' (options: zero, one, two)"},
           {"label", 3, "parameter 'label': expects a string"},
           {"reset", 1, "parameter 'reset': a OfxParamTypePushButton holds no value"},
           {"flag", json{{"keys", {{1, 0}, {2, 1}}}}, "booleans and choices do not animate"}}) {
    const std::string bad = write_graph(
        dir / "bad.json", "1",
        {read_node("plate", in), effect_node("p", "org.mien.test.Params", {{"Source", "plate"}}, {{name, value}}),
         write_node("out", out, "p")});
    const RunResult refused = run_render({bad});
    EXPECT_EQ(refused.status, 1) << name;
    EXPECT_NE(refused.errors.find(message), std::string::npos) << name << ": " << refused.errors;
  }
}

struct GraphError {
  const char* what;
  std::function<json(const std::string& in, const std::string& out)> nodes;
  const char* message;
};

// A write node may replace neither a read node's frames (however the path is spelt) nor
// another write node's: refused before any frame is written, every input byte for byte kept.
TEST(MienRender, AWriteNodeOverItsInputOrAnotherWriteNodeIsRefusedBeforeAnyFrame) {
  TempDir dir;
  const std::string in = write_fixture(dir / "src", "plate", 1, 2, kDisplay);
  const std::string before = file_bytes(FrameSequence(in).path(1));
  fs::create_directory_symlink(dir / "src", dir / "linked");
  const std::string respelt = (dir / "src" / ".." / "src" / "plate.####.exr").string();
  const std::string linked = (dir / "linked" / "plate.####.exr").string();
  const std::string out = (dir / "out.####.exr").string();
  for (const std::string& target : {in, respelt, linked}) {
    const std::string graph =
        write_graph(dir / "g.json", "1-2", {read_node("p", in), write_node("o", target, "p")});
    const RunResult run = run_render({graph});
    EXPECT_EQ(run.status, 1) << target;
    EXPECT_NE(run.errors.find("write node 'o': "), std::string::npos) << run.errors;
    EXPECT_NE(run.errors.find("refusing to overwrite"), std::string::npos) << run.errors;
    EXPECT_EQ(file_bytes(FrameSequence(in).path(1)), before) << target;
  }
  const std::string twice =
      write_graph(dir / "g.json", "1-2",
                  {read_node("p", in), write_node("a", out, "p"), write_node("b", out, "p")});
  const RunResult run = run_render({twice});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.errors.find("write node 'b': "), std::string::npos) << run.errors;
  EXPECT_NE(run.errors.find("is also written by write node 'a': give two outputs two names"),
            std::string::npos)
      << run.errors;
  EXPECT_FALSE(fs::exists(FrameSequence(out).path(1)));
}

TEST(MienRender, GraphErrorsNameTheNodeAndExitNonZero) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 1, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  const std::vector<GraphError> cases = {
      {"missing plug-in",
       [](auto in, auto out) {
         return json{read_node("p", in), effect_node("x", "org.mien.nope", {{"Source", "p"}}),
                     write_node("o", out, "x")};
       },
       "node 'x': no plug-in 'org.mien.nope' on the plug-in path"},
      {"unknown clip",
       [](auto in, auto out) {
         return json{read_node("p", in), effect_node("x", "org.mien.test.Invert", {{"Src", "p"}}),
                     write_node("o", out, "x")};
       },
       "no input clip 'Src' (its clips: Source)"},
      {"unknown parameter",
       [](auto in, auto out) {
         return json{read_node("p", in),
                     effect_node("x", "org.mien.test.TemporalMix", {{"A", "p"}, {"B", "p"}}, {{"gain", 2}}),
                     write_node("o", out, "x")};
       },
       "node 'x' (org.mien.test.TemporalMix 1.0): parameter 'gain': the plug-in has no such parameter"},
      {"unconnected clip",
       [](auto in, auto out) {
         return json{read_node("p", in), effect_node("x", "org.mien.test.TemporalMix", {{"A", "p"}}),
                     write_node("o", out, "x")};
       },
       "its clip 'B' is not optional and not connected"},
      {"unknown input node",
       [](auto, auto out) { return json{write_node("o", out, "ghost")}; },
       "no node is named 'ghost'"},
  };
  for (const auto& c : cases) {
    const std::string graph = write_graph(dir / "g.json", "1", c.nodes(in, out));
    const RunResult run = run_render({graph});
    EXPECT_EQ(run.status, 1) << c.what;
    EXPECT_NE(run.errors.find(c.message), std::string::npos) << c.what << ": " << run.errors;
  }
  // A chunk outside the graph's range, and a render scale that is not 1/N.
  const std::string valid = write_graph(dir / "valid.json", "1",
                                        {read_node("p", in), write_node("o", out, "p")});
  const RunResult chunk = run_render({valid, "--frames", "5"});
  EXPECT_EQ(chunk.status, 1);
  EXPECT_NE(chunk.errors.find("frame 5: --frames: not in the graph's frame range 1"), std::string::npos)
      << chunk.errors;
  const RunResult proxy = run_render({valid, "--proxy", "0.3"});
  EXPECT_EQ(proxy.status, 2);
  EXPECT_NE(proxy.errors.find("--proxy takes 1, 0.5, 0.25 or another 1/N"), std::string::npos) << proxy.errors;
  for (const char* tile : {"0x64", "64", "64x64x2", "-8x8", "64x"}) {
    const RunResult tiled = run_render({valid, "--tile", tile});
    EXPECT_EQ(tiled.status, 2) << tile;
    EXPECT_NE(tiled.errors.find("--tile takes WxH"), std::string::npos) << tile << ": " << tiled.errors;
  }
  // Render scales that pass no parser: not a number, or a frame of a pixel or two.
  for (const char* scale : {"nan", "1e-300", "0.0001", "inf"}) {
    const RunResult tiny = run_render({valid, "--proxy", scale});
    EXPECT_EQ(tiny.status, 2) << scale;
    EXPECT_NE(tiny.errors.find("N at most 64"), std::string::npos) << scale << ": " << tiny.errors;
  }
  // An empty --frames (a farm task's token that did not expand) renders nothing, not everything.
  for (const char* empty : {"", "  "}) {
    const RunResult none = run_render({valid, "--frames", empty});
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.errors.find("--frames is empty"), std::string::npos) << none.errors;
  }
  EXPECT_FALSE(fs::exists(FrameSequence(out).path(1)));
  std::ofstream(dir / "broken.json") << "{\"schema\": ";
  const RunResult broken = run_render({(dir / "broken.json").string()});
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.errors.find("not valid JSON"), std::string::npos) << broken.errors;
  EXPECT_FALSE(fs::exists(FrameSequence(out).path(1)));
}

}  // namespace
}  // namespace mien::test
