#include "render_fixture.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "mien/image/frame_sequence.hpp"

namespace fs = std::filesystem;

namespace mien::test {

float fixture_value(int x, int y, int c, int frame) {
  return static_cast<float>((x * 7 + y * 13 + c * 5 + frame * 3) % 31) / 32.0f + 0.01f * c;
}

std::string write_fixture(const fs::path& folder, const std::string& name, int first, int last,
                          Rect display, Rect data, float pixel_aspect) {
  if (data.width == 0) data = display;
  fs::create_directories(folder);
  const std::string pattern = (folder / (name + ".####.exr")).string();
  const FrameSequence sequence(pattern);
  for (int frame = first; frame <= last; ++frame) {
    Image image;
    image.display_window = display;
    image.data_window = data;
    image.channels = {"R", "G", "B", "A"};
    image.pixel_aspect = pixel_aspect;
    image.pixels.resize(image.value_count());
    for (int y = 0; y < data.height; ++y)
      for (int x = 0; x < data.width; ++x)
        for (int c = 0; c < 4; ++c) image.at(x, y, c) = fixture_value(x, y, c, frame);
    write_image(sequence.path(frame), image);
  }
  return pattern;
}

std::string write_graph(const fs::path& path, const std::string& frames, const nlohmann::json& nodes) {
  const nlohmann::json graph = {
      {"schema", "mien-render-graph"}, {"version", 1}, {"frames", frames}, {"nodes", nodes}};
  std::ofstream(path) << graph.dump(2);
  return path.string();
}

namespace {

std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

RunResult run_render(const std::vector<std::string>& arguments, const std::string& plugin_path) {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("mien-render-run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string command = "OFX_PLUGIN_PATH=" + quote(plugin_path) + " " + quote(MIEN_RENDER_PATH);
  for (const auto& argument : arguments) command += " " + quote(argument);
  command += " >" + quote(base.string() + ".out") + " 2>" + quote(base.string() + ".err");
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.output = slurp(base.string() + ".out");
  result.errors = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return result;
}

Image read_frame(const std::string& pattern, int frame) {
  return read_image(FrameSequence(pattern).path(frame));
}

}  // namespace mien::test
