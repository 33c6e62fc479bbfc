// Shared by the tests that run mien-render: fixture frames written in code, graph files,
// and the host run as a separate process (as a farm runs it), with its exit status and
// error output.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mien/image/image.hpp"

namespace mien::test {

// The value fixture frames hold at (x, y) of the data window, channel c, frame f: distinct
// enough that a shifted, flipped or mixed-up frame cannot match.
float fixture_value(int x, int y, int c, int frame);

// Writes frames `first`..`last` of `folder/name.####.exr`: RGBA float, `display` the
// display window, `data` the data window (display when empty). Returns the pattern.
std::string write_fixture(const std::filesystem::path& folder, const std::string& name, int first,
                          int last, Rect display, Rect data = {}, float pixel_aspect = 1.0f);

// A graph file of `nodes` over `frames`.
std::string write_graph(const std::filesystem::path& path, const std::string& frames,
                        const nlohmann::json& nodes);

struct RunResult {
  int status = -1;  // exit status; -1 when killed by a signal
  std::string errors;
  std::string output;
};
// Runs mien-render with `arguments` and OFX_PLUGIN_PATH set to `plugin_path` (the build's
// bundles unless told).
RunResult run_render(const std::vector<std::string>& arguments,
                     const std::string& plugin_path = MIEN_OFX_PLUGIN_DIR);

// Frame `frame` of `pattern`.
Image read_frame(const std::string& pattern, int frame);

}  // namespace mien::test
