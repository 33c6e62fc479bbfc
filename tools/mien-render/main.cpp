// mien-render: a headless OpenFX host. Lists the plug-ins on the plug-in path, or renders
// a node graph (docs/formats.md, "mien-render graph") on EXR sequences:
//   mien-render --list [--plugin-path DIR]...
//   mien-render GRAPH.json [--frames 1001-1100] [--threads N] [--proxy 0.5] [--tile WxH] [--keep-going]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "graph.hpp"
#include "host.hpp"
#include "listing.hpp"
#include "mien/base/error.hpp"
#include "mien/base/utf8.hpp"
#include "mien/image/frame_sequence.hpp"
#include "ofxImageEffect.h"
#include "plugin_cache.hpp"
#include "renderer.hpp"
#include "suites.hpp"

namespace {

constexpr const char* kUsage =
    "usage: mien-render --list [--plugin-path DIR]...\n"
    "       mien-render GRAPH.json [--plugin-path DIR]... [--frames RANGE] [--threads N]\n"
    "                   [--proxy SCALE] [--tile WxH] [--keep-going] [--press-only | --skip-press]\n"
    "                   [--emulate QUIRK]...\n"
    "  --plugin-path DIR  also look for *.ofx.bundle under DIR (after $OFX_PLUGIN_PATH)\n"
    "  --frames RANGE     render these frames of the graph's range, e.g. 1001-1020 (a farm chunk)\n"
    "  --threads N        frames rendered at once (default 1)\n"
    "  --proxy SCALE      render scale 1, 0.5, 0.25... (1/N); output frames are that size\n"
    "  --tile WxH         render plug-ins that support tiles in windows of at most W x H\n"
    "                     pixels, each its own output image, as tiling hosts do (default:\n"
    "                     the whole frame at once)\n"
    "  --keep-going       render the other frames after one fails (the exit status is still 1)\n"
    "  --press-only       run the graph's \"press\" analyses (track, fit, retime...) and render "
    "nothing\n"
    "  --skip-press       render without running them (their sidecars are on disk: farm chunks)\n"
    "  --emulate QUIRK    behave as some other hosts do, to test plug-ins against them "
    "(repeatable):\n"
    "                     rod-in-pixels       clip regions of definition in pixels at the render\n"
    "                                         scale, not canonical units (MLT's melt)\n"
    "                     no-temporal-access  no frames but the one rendered (melt)\n"
    "                     instance-per-frame  every effect instance destroyed and created again\n"
    "                                         for each frame, frames one at a time (melt)\n"
    "                     depths=D1,D2        the pixel depths the host says it takes, e.g.\n"
    "                                         OfxBitDepthByte,OfxBitDepthShort (images stay "
    "float)\n"
    "                     no-suite=NAME       no suite NAME, e.g. OfxParameterSuite (repeatable)\n";

// A proxy scale below 1/64 (a 1080p plate at 30 x 17 pixels) is a typing error, not a preview.
constexpr int kMaxProxyFactor = 64;

struct Arguments {
  bool list = false;
  std::string graph;
  std::vector<std::string> plugin_paths;
  std::optional<std::string> frames;  // --frames as given
  unsigned threads = 1;
  int proxy_factor = 1;
  int tile_width = 0, tile_height = 0;
  bool keep_going = false;
  bool press_only = false;
  bool skip_press = false;
  bool rod_in_pixels = false;
  bool no_temporal_access = false;
  bool instance_per_frame = false;
  std::vector<std::string> pixel_depths;  // empty: float, this host's
  std::vector<std::string> withheld_suites;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr, "mien-render: error: %s\n%s", what.c_str(), kUsage);
  std::exit(2);
}

// --emulate depths=: the specification's depth names, comma separated.
std::vector<std::string> depth_list(const std::string& text) {
  static const char* const known[] = {kOfxBitDepthNone, kOfxBitDepthByte, kOfxBitDepthShort,
                                      kOfxBitDepthHalf, kOfxBitDepthFloat};
  std::vector<std::string> depths;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string depth = text.substr(start, comma - start);
    if (std::find(std::begin(known), std::end(known), depth) == std::end(known))
      usage_error("--emulate depths=: '" + depth +
                  "' is not a depth (OfxBitDepthByte, OfxBitDepthShort, OfxBitDepthHalf, "
                  "OfxBitDepthFloat)");
    depths.push_back(depth);
    if (comma == std::string::npos) return depths;
    start = comma + 1;
  }
}

Arguments parse(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    // Names reach the nodes' JSON sidecars, which hold UTF-8 only (mien/base/utf8.hpp).
    if (!mien::is_utf8(arg))
      usage_error("argument " + std::to_string(i) + " ('" + mien::escape_non_utf8(arg) +
                  "') is not UTF-8 text; rename the file");
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--list") {
      args.list = true;
    } else if (arg == "--plugin-path") {
      args.plugin_paths.push_back(value());
    } else if (arg == "--frames") {
      args.frames = value();
      // A farm task whose frame token did not expand must not render the whole shot.
      if (args.frames->find_first_not_of(" \t") == std::string::npos)
        usage_error(
            "--frames is empty: give a range, e.g. 1001-1020 (leave --frames out for the graph's "
            "range)");
    } else if (arg == "--threads") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 256) usage_error("--threads takes a number from 1 to 256");
      args.threads = static_cast<unsigned>(n);
    } else if (arg == "--proxy") {
      const std::string v = value();
      char* end = nullptr;
      const double scale = std::strtod(v.c_str(), &end);
      const double factor = scale > 0 ? 1.0 / scale : 0;
      if (*end || !std::isfinite(scale) || scale <= 0 || scale > 1 || factor > kMaxProxyFactor ||
          std::abs(factor - std::round(factor)) > 1e-9)
        usage_error("--proxy takes 1, 0.5, 0.25 or another 1/N, N at most " +
                    std::to_string(kMaxProxyFactor));
      args.proxy_factor = static_cast<int>(std::round(factor));
    } else if (arg == "--tile") {
      const std::string v = value();
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(v.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 100000 ||
          h > 100000)
        usage_error("--tile takes WxH, e.g. 256x128");
      args.tile_width = w;
      args.tile_height = h;
    } else if (arg == "--keep-going") {
      args.keep_going = true;
    } else if (arg == "--press-only") {
      args.press_only = true;
    } else if (arg == "--skip-press") {
      args.skip_press = true;
    } else if (arg == "--emulate") {
      const std::string quirk = value();
      if (quirk == "rod-in-pixels")
        args.rod_in_pixels = true;
      else if (quirk == "no-temporal-access")
        args.no_temporal_access = true;
      else if (quirk == "instance-per-frame")
        args.instance_per_frame = true;
      else if (quirk.rfind("depths=", 0) == 0)
        args.pixel_depths = depth_list(quirk.substr(7));
      else if (quirk.rfind("no-suite=", 0) == 0 && quirk.size() > 9)
        args.withheld_suites.push_back(quirk.substr(9));
      else
        usage_error(
            "--emulate takes rod-in-pixels, no-temporal-access, instance-per-frame, depths=LIST "
            "or no-suite=NAME");
    } else if (!arg.empty() && arg[0] == '-') {
      usage_error("unknown option " + arg);
    } else if (args.graph.empty()) {
      args.graph = arg;
    } else {
      usage_error("one graph file at a time");
    }
  }
  if (!args.list && args.graph.empty()) usage_error("give a graph file or --list");
  if (args.press_only && args.skip_press) usage_error("--press-only and --skip-press exclude each other");
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  using namespace mien::render;
  try {
    if (args.no_temporal_access) set_temporal_clip_access(false);
    if (!args.pixel_depths.empty()) set_supported_pixel_depths(args.pixel_depths);
    for (const std::string& suite : args.withheld_suites) withhold_suite(suite);
    PluginCache plugins;
    plugins.scan(args.plugin_paths);
    if (args.list) {
      const bool ok = list_plugins(plugins, std::cout);
      plugins.unload_all();
      return ok ? 0 : 1;
    }
    const Graph graph = load_graph(args.graph);
    std::vector<int> frames = graph.frames;
    if (args.frames) {
      frames = mien::parse_frame_range(*args.frames);
      for (int frame : frames)
        if (!std::binary_search(graph.frames.begin(), graph.frames.end(), frame))
          throw mien::Error({args.graph, frame, "--frames"}, "not in the graph's frame range " +
                                                                mien::format_frame_range(graph.frames));
    }
    check_graph_outputs(graph, frames);  // before any plug-in runs or frame is written
    set_timeline_bounds(graph.frames.front(), graph.frames.back());
    set_multithread_cpus(std::max(1u, std::thread::hardware_concurrency()));
    RenderOptions options;
    options.threads = args.threads;
    options.proxy_factor = args.proxy_factor;
    options.tile_width = args.tile_width;
    options.tile_height = args.tile_height;
    options.keep_going = args.keep_going;
    options.press = !args.skip_press;
    options.rod_in_pixels = args.rod_in_pixels;
    options.instance_per_frame = args.instance_per_frame;
    int failed = 0;
    {
      Renderer renderer(graph, plugins, options);
      renderer.prepare();
      if (!args.press_only) failed = renderer.render(frames);
    }
    plugins.unload_all();
    if (failed) {
      std::fprintf(stderr, "mien-render: %d of %zu frames failed\n", failed, frames.size());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mien-render: error: %s\n", e.what());
    return 1;
  }
}
