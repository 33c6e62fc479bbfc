// mien-render against test plug-ins that declare what openfx-misc's filters declare
// (tests/ofx/host_mapping_test_plugins.cpp): an unconnected optional Alpha-only Mask clip, a
// connected one, RGB and Alpha clips, a temporal offset as an identity with the read node's
// before/after rules, a moved region of definition. Every output pixel checked exactly.
#include <gtest/gtest.h>

#include <filesystem>

#include "mien/image/frame_sequence.hpp"
#include "render_fixture.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace mien::test {
namespace {

using nlohmann::json;

const Rect kDisplay{0, 0, 8, 6};

json read_node(const std::string& name, const std::string& pattern, json rules = json::object()) {
  json node = {{"name", name}, {"read", pattern}};
  node.update(rules);
  return node;
}
json write_node(const std::string& name, const std::string& pattern, const std::string& input) {
  return {{"name", name}, {"write", pattern}, {"input", input}};
}
json effect_node(const std::string& name, const std::string& plugin, json inputs,
                 json params = json::object()) {
  return {{"name", name}, {"plugin", plugin}, {"inputs", inputs}, {"params", params}};
}

float inverted(float mask, float source) { return (1.0f - mask) * source + mask * (1.0f - source); }

// openfx-misc's Invert, Clamp and Gamma declare an optional Mask clip that takes Alpha only;
// left unconnected it is not the host's business (this host once refused them all for it).
TEST(HostMapping, AnUnconnectedAlphaOnlyMaskClipIsNotChecked) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 2, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  const std::string graph =
      write_graph(dir / "g.json", "1-2",
                  {read_node("plate", in),
                   effect_node("inv", "org.mien.test.MaskedInvert", {{"Source", "plate"}}),
                   write_node("out", out, "inv")});
  const RunResult run = run_render({graph});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (int frame = 1; frame <= 2; ++frame) {
    const Image image = read_frame(out, frame);
    for (int y = 0; y < kDisplay.height; ++y)
      for (int x = 0; x < kDisplay.width; ++x) {
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(image.at(x, y, c), 1.0f - fixture_value(x, y, c, frame)) << x << "," << y;
        ASSERT_EQ(image.at(x, y, 3), fixture_value(x, y, 3, frame));
      }
  }
}

// Connected to an RGBA node, an Alpha-only clip gets that node's A channel alone.
TEST(HostMapping, AConnectedAlphaOnlyClipGetsTheAChannel) {
  TempDir dir;
  const std::string in = write_fixture(dir / "plate", "plate", 1, 2, kDisplay);
  const std::string matte = write_fixture(dir / "matte", "matte", 11, 12, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  // The matte's frames are 11-12: TimeOffset -10 lines them up with the plate's.
  const std::string graph = write_graph(
      dir / "g.json", "1-2",
      {read_node("plate", in), read_node("matte", matte),
       effect_node("later", "org.mien.test.TimeOffset", {{"Source", "matte"}}, {{"offset", -10}}),
       effect_node("inv", "org.mien.test.MaskedInvert", {{"Source", "plate"}, {"Mask", "later"}}),
       write_node("out", out, "inv")});
  const RunResult run = run_render({graph});
  ASSERT_EQ(run.status, 0) << run.errors;
  for (int frame = 1; frame <= 2; ++frame) {
    const Image image = read_frame(out, frame);
    for (int y = 0; y < kDisplay.height; ++y)
      for (int x = 0; x < kDisplay.width; ++x) {
        const float mask = fixture_value(x, y, 3, frame + 10);
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(image.at(x, y, c), inverted(mask, fixture_value(x, y, c, frame)))
              << x << "," << y;
        ASSERT_EQ(image.at(x, y, 3), fixture_value(x, y, 3, frame));
      }
  }
}

// A plug-in that takes RGB gets R, G, B; its Alpha output reaches the writer as (0, 0, 0, A).
TEST(HostMapping, RgbInputsAndAnAlphaOutputAreMappedAtThePluginsBoundary) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 1, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  for (const std::string tile : {"", "3x2"}) {
    const std::string graph = write_graph(
        dir / "g.json", "1",
        {read_node("plate", in), effect_node("matte", "org.mien.test.Matte", {{"Source", "plate"}}),
         write_node("out", out, "matte")});
    std::vector<std::string> arguments{graph};
    if (!tile.empty()) arguments.insert(arguments.end(), {"--tile", tile});
    const RunResult run = run_render(arguments);
    ASSERT_EQ(run.status, 0) << run.errors;
    const Image image = read_frame(out, 1);
    ASSERT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
    for (int y = 0; y < kDisplay.height; ++y)
      for (int x = 0; x < kDisplay.width; ++x) {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(image.at(x, y, c), 0.0f) << tile;
        ASSERT_EQ(image.at(x, y, 3), fixture_value(x, y, 0, 1) + fixture_value(x, y, 1, 1)) << tile;
      }
  }
}

// TimeOffset +2 over frames 1-5 asks the plate for frames -1 and 0: by default they are its
// first frame, held (as Nuke's and Natron's Read); "black" and "error" as they say.
TEST(HostMapping, ATimeOffsetPastTheSequenceFollowsTheReadNodesBeforeRule) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 5, kDisplay);
  const std::string out = (dir / "out.####.exr").string();
  for (const std::string rule : {"", "hold", "black", "error"}) {
    SCOPED_TRACE("before: " + rule);
    const json rules = rule.empty() ? json::object() : json{{"before", rule}};
    const std::string graph = write_graph(
        dir / "g.json", "1-5",
        {read_node("plate", in, rules),
         effect_node("offset", "org.mien.test.TimeOffset", {{"Source", "plate"}}, {{"offset", 2}}),
         write_node("out", out, "offset")});
    for (int frame = 1; frame <= 5; ++frame) fs::remove(FrameSequence(out).path(frame));
    const RunResult run = run_render({graph, "--keep-going"});
    if (rule == "error") {
      EXPECT_EQ(run.status, 1);
      EXPECT_NE(
          run.errors.find("frame 1: node 'plate': frame -1 is before the sequence (on disk: 1-5)"),
          std::string::npos)
          << run.errors;
      EXPECT_FALSE(fs::exists(FrameSequence(out).path(1)));
      EXPECT_FALSE(fs::exists(FrameSequence(out).path(2)));
      EXPECT_TRUE(fs::exists(FrameSequence(out).path(3)));
      continue;
    }
    ASSERT_EQ(run.status, 0) << run.errors;
    for (int frame = 1; frame <= 5; ++frame) {
      const Image image = read_frame(out, frame);
      for (int y = 0; y < kDisplay.height; ++y)
        for (int x = 0; x < kDisplay.width; ++x)
          for (int c = 0; c < 4; ++c) {
            const float expected = frame > 2         ? fixture_value(x, y, c, frame - 2)
                                   : rule == "black" ? 0.0f
                                                     : fixture_value(x, y, c, 1);
            ASSERT_EQ(image.at(x, y, c), expected) << "frame " << frame;
          }
    }
  }
}

// A frame missing inside a sequence is never held or guessed: the frame that needs it fails,
// naming the missing file; the others render.
TEST(HostMapping, AFrameMissingInsideTheSequenceFailsNamingTheFile) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 5, kDisplay);
  fs::remove(FrameSequence(in).path(3));
  const std::string out = (dir / "out.####.exr").string();
  const std::string graph = write_graph(
      dir / "g.json", "1-5",
      {read_node("plate", in),
       effect_node("offset", "org.mien.test.TimeOffset", {{"Source", "plate"}}, {{"offset", 1}}),
       write_node("out", out, "offset")});
  const RunResult run = run_render({graph, "--keep-going"});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.errors.find("frame 4: node 'plate': frame 3 is missing inside the sequence: " +
                            FrameSequence(in).path(3) + " (on disk: 1-5)"),
            std::string::npos)
      << run.errors;
  EXPECT_FALSE(fs::exists(FrameSequence(out).path(4)));
  for (int frame : {1, 2, 3, 5})
    EXPECT_TRUE(fs::exists(FrameSequence(out).path(frame))) << frame << run.errors;
}

TEST(HostMapping, ABadBeforeOrAfterRuleIsAGraphError) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 1, kDisplay);
  const std::string graph =
      write_graph(dir / "g.json", "1",
                  {read_node("plate", in, {{"after", "loop"}}),
                   write_node("out", (dir / "out.####.exr").string(), "plate")});
  const RunResult run = run_render({graph});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.errors.find("node 'plate'.after: must be \"hold\", \"black\" or \"error\""),
            std::string::npos)
      << run.errors;
}

// A moved region of definition (a Transform's translation) moves the written data window;
// at proxy 0.5 the shift halves with the frame, against the same plate written unshifted.
TEST(HostMapping, AShiftedRegionOfDefinitionMovesTheDataWindowAtEveryScale) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 1, kDisplay);
  const std::string plain = (dir / "plain.####.exr").string();
  const std::string moved = (dir / "moved.####.exr").string();
  const std::string graph = write_graph(
      dir / "g.json", "1",
      {read_node("plate", in),
       effect_node("shift", "org.mien.test.Shift", {{"Source", "plate"}}, {{"dx", 4}, {"dy", -2}}),
       write_node("plain", plain, "plate"), write_node("moved", moved, "shift")});
  for (const std::string proxy : {"1", "0.5"}) {
    SCOPED_TRACE("proxy " + proxy);
    const RunResult run = run_render({graph, "--proxy", proxy});
    ASSERT_EQ(run.status, 0) << run.errors;
    const Image a = read_frame(plain, 1), b = read_frame(moved, 1);
    const int step = proxy == "1" ? 1 : 2;
    // Canonical y is up, file rows run down: dy = -2 moves the window down the file.
    EXPECT_EQ(b.data_window, (Rect{a.data_window.x + 4 / step, a.data_window.y + 2 / step,
                                   a.data_window.width, a.data_window.height}));
    EXPECT_EQ(b.display_window, a.display_window);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << i;
  }
}

// One frame of another size in a plate (#27, item 5): it would be composed into the first
// frame's project at the wrong place and size. That frame fails naming its file and both
// sizes; the others render.
TEST(HostMapping, AFrameOfAnotherSizeInAReadNodeFailsNamingTheFile) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 3, kDisplay);
  write_fixture(dir.path(), "plate", 2, 2, Rect{0, 0, 16, 12});
  const std::string out = (dir / "out.####.exr").string();
  const std::string graph =
      write_graph(dir / "g.json", "1-3",
                  {read_node("plate", in),
                   effect_node("shift", "org.mien.test.Shift", {{"Source", "plate"}}, {{"dx", 1}}),
                   write_node("out", out, "shift")});
  const RunResult run = run_render({graph, "--keep-going"});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(
      run.errors.find(FrameSequence(in).path(2) +
                      ": frame 2: node 'plate': the frame is 16x12 (pixel aspect 1), "
                      "the sequence's first frame 8x6 (pixel aspect 1): one read node is one shot"),
      std::string::npos)
      << run.errors;
  EXPECT_FALSE(fs::exists(FrameSequence(out).path(2)));
  EXPECT_TRUE(fs::exists(FrameSequence(out).path(1))) << run.errors;
  EXPECT_TRUE(fs::exists(FrameSequence(out).path(3))) << run.errors;
}

// A region of definition no image can have (#27, item 12): the frame fails naming the node,
// the frame and the region, before anything is allocated; the other frames are not affected
// by it (--keep-going renders nothing either way, each frame asks the same region).
TEST(HostMapping, ARegionOfDefinitionThatIsNotAnImageFailsNamingTheNode) {
  TempDir dir;
  const std::string in = write_fixture(dir.path(), "plate", 1, 2, kDisplay);
  const std::pair<int, const char*> faults[] = {
      {1, "(0, 0)-(nan, 6) is not a finite rectangle"},
      {2, "(0, 0)-(60000, 60000) is 60000 x 60000 pixels, larger than this host renders"},
      {3, "(0, 0)-(1e+09, 6) is 1000000008 x 6 pixels, larger than this host renders"},
      {4, "(8, 0)-(0, 6) is inverted"},
      {5, "(1.5e+09, 0)-(1.5e+09, 6) lies beyond 2^30 pixels"}};
  for (const auto& [fault, message] : faults) {
    SCOPED_TRACE(message);
    const std::string out = (dir / ("out" + std::to_string(fault) + ".####.exr")).string();
    const std::string graph =
        write_graph(dir / "g.json", "1-2",
                    {read_node("plate", in),
                     effect_node("shift", "org.mien.test.Shift", {{"Source", "plate"}},
                                 {{"region_fault", fault}}),
                     write_node("out", out, "shift")});
    const RunResult run = run_render({graph, "--keep-going"});
    EXPECT_EQ(run.status, 1);
    for (int frame : {1, 2}) {
      EXPECT_NE(
          run.errors.find("frame " + std::to_string(frame) +
                          ": node 'shift' (org.mien.test.Shift 1.0): its region of definition " +
                          message),
          std::string::npos)
          << run.errors;
      EXPECT_FALSE(fs::exists(FrameSequence(out).path(frame)));
    }
  }
}

}  // namespace
}  // namespace mien::test
