// `mien farm GRAPH.json --chunk N -o job.xml`: an OpenCue job that renders a mien-render
// graph on a render farm (docs/farm.md). Layer "analyse" runs the graph's analyses once
// (`mien-render --press-only`: track, fit, retime over the whole shot); layer "render"
// renders the frames in chunks of N (`mien-render --skip-press --frames A-B`), each chunk a
// task of its own, after "analyse" has succeeded.
#include <pwd.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"
#include "opencue_spec.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien farm GRAPH.json --chunk N -o JOB.xml [--name JOB] [--show SHOW] [--shot SHOT]\n"
    "                 [--user USER] [--mien-render PATH] [--plugin-path DIR]... [--threads N]\n"
    "                 [--workdir DIR] [--env NAME=VALUE]...\n"
    "  GRAPH     a mien-render graph (docs/formats.md); its frames are the job's frames\n"
    "  --chunk   frames per render task\n"
    "  -o        the OpenCue job specification to write (submit it with cuesubmit or pycue)\n"
    "  --name    the job's name (default: the graph file's name without .graph.json)\n"
    "  --show    OpenCue show (default: $SHOW, else \"testing\"); --shot (default: $SHOT, else\n"
    "            the job's name); --user (default: $USER; cuebot refuses root)\n"
    "  --mien-render  the host on the render nodes (default: mien-render on their PATH)\n"
    "  --plugin-path  passed to every mien-render command (made absolute)\n"
    "  --threads frames each render task renders at once (mien-render --threads; default 1)\n"
    "  --workdir where the tasks run, for the graph's relative paths (default: this folder)\n"
    "  --env     an environment variable for every task, e.g. MIEN_CACHE=/shows/cache/mien\n"
    "Every path must be the same on the render nodes (a shared file system).\n";

// The frame token cuebot fills in per task (DispatchSupportService.prepareRqdRunFrame):
// #FRAME_START# is the task's first frame, #FRAME_END# that plus the chunk size minus one,
// whether or not the layer's range goes that far.
constexpr const char* kChunkFrames = "#FRAME_START#-#FRAME_END#";

// One word of a POSIX shell line: RQD runs the command through /bin/sh.
std::string shell_word(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string absolute(const std::string& path) {
  std::string result = std::filesystem::absolute(path).lexically_normal().string();
  if (result.size() > 1 && result.back() == '/') result.pop_back();  // "." gives "/dir/"
  return result;
}

struct GraphFrames {
  std::vector<int> frames;
  std::string text;  // as the graph gives them
};

// The graph's frame range: all the job needs of it. mien-render checks the rest.
GraphFrames read_graph_frames(const std::string& path) {
  nlohmann::json graph;
  try {
    graph = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error({path, {}, {}}, std::string("not valid JSON: ") + e.what());
  }
  if (!graph.is_object() || graph.value("schema", nlohmann::json()) != "mien-render-graph")
    throw Error({path, {}, "schema"}, "not a mien-render graph (schema \"mien-render-graph\")");
  if (graph.value("version", nlohmann::json()) != 1)
    throw Error({path, {}, "version"}, "this build reads mien-render graphs of version 1");
  if (!graph.contains("frames") || !graph["frames"].is_string())
    throw Error({path, {}, "frames"}, "needs the graph's frame range as a string, e.g. \"1001-1100\"");
  GraphFrames result;
  result.text = graph["frames"].get<std::string>();
  try {
    result.frames = parse_frame_range(result.text);
  } catch (const Error& e) {
    throw Error({path, {}, "frames"}, e.message());
  }
  // OpenCue names a task by its first frame, four to six digits ("0001-render").
  for (int frame : result.frames)
    if (frame < 0 || frame > 999999)
      throw Error({path, frame, "frames"}, "OpenCue frames run from 0 to 999999");
  return result;
}

std::string range_text(int first, int last) {
  return first == last ? std::to_string(first) : std::to_string(first) + "-" + std::to_string(last);
}

// The render layers. A task's #FRAME_END# is its first frame plus the chunk minus one even
// past the layer's end or across a gap of a frame set, and #FRAMESPEC# drops the last frame
// of a layer's last chunk (FrameSet.getChunk), so neither can name a short last chunk. Each
// run of consecutive frames therefore gets a layer of whole chunks and, when the run is not
// a multiple of the chunk, a layer holding the rest as one chunk: every task's tokens name
// exactly its frames.
std::vector<opencue::Layer> render_layers(const std::vector<int>& frames, int chunk,
                                          const std::string& command) {
  std::vector<opencue::Layer> layers;
  auto add = [&](int first, int last, int size) {
    opencue::Layer layer;
    layer.name = layers.empty() ? "render" : "render_" + std::to_string(layers.size() + 1);
    layer.command = command;
    layer.range = range_text(first, last);
    layer.chunk = size;
    layers.push_back(layer);
  };
  for (size_t begin = 0; begin < frames.size();) {
    size_t end = begin + 1;
    while (end < frames.size() && frames[end] == frames[end - 1] + 1) ++end;
    const int first = frames[begin];
    const int count = static_cast<int>(end - begin);
    const int whole = count / chunk * chunk;
    if (whole > 0) add(first, first + whole - 1, chunk);
    if (count > whole) add(first + whole, first + count - 1, count - whole);
    begin = end;
  }
  return layers;
}

std::string default_user() {
  if (const char* user = std::getenv("USER"); user && *user) return user;
  if (const passwd* entry = getpwuid(geteuid())) return entry->pw_name;
  return "";
}

std::string default_job_name(const std::string& graph_path) {
  std::string name = std::filesystem::path(graph_path).filename().string();
  for (const char* suffix : {".json", ".graph"})
    if (name.size() > std::string(suffix).size() &&
        name.compare(name.size() - std::string(suffix).size(), std::string::npos, suffix) == 0)
      name.erase(name.size() - std::string(suffix).size());
  return name;
}

int run_farm(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args,
                    {"chunk", "out", "name", "show", "shot", "user", "mien-render", "plugin-path",
                     "threads", "workdir", "env"},
                    {}, {"plugin-path", "env"});
  if (a.positional().size() != 1) throw Error({{}, {}, "farm"}, std::string("\n") + kUsage);
  const std::string graph_path = a.positional()[0];
  const int chunk = a.get_int("chunk", 0, 1, 100000);
  if (!a.has("chunk")) throw Error({{}, {}, "--chunk"}, "is required");
  const int threads = a.get_int("threads", 1, 1, 256);
  const std::string out_path = a.require("out");
  check_outputs({graph_path}, {out_path});
  const GraphFrames graph = read_graph_frames(graph_path);

  opencue::Job job;
  job.name = a.get("name", default_job_name(graph_path));
  const char* show = std::getenv("SHOW");
  const char* shot = std::getenv("SHOT");
  job.show = a.get("show", show && *show ? show : "testing");
  job.shot = a.get("shot", shot && *shot ? shot : job.name);
  job.user = a.get("user", default_user());
  if (job.user == "root" && !a.has("user"))
    throw Error({{}, {}, "--user"}, "you are root, and cuebot refuses jobs of root: give --user");
  for (const std::string& assignment : a.all("env")) {
    const size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      throw Error({{}, {}, "--env"}, "'" + assignment + "': give NAME=VALUE");
    job.environment.push_back({assignment.substr(0, equals), assignment.substr(equals + 1)});
  }

  // The host, the graph and the plug-ins by absolute path; the graph's own relative paths
  // are relative to the working folder, which RQD would otherwise set to its temporary one.
  std::string host = a.get("mien-render", "mien-render");
  if (host.find('/') != std::string::npos) host = absolute(host);
  std::string base = "cd " + shell_word(absolute(a.get("workdir", "."))) + " && " +
                     shell_word(host) + " " + shell_word(absolute(graph_path));
  for (const std::string& folder : a.all("plugin-path"))
    base += " --plugin-path " + shell_word(absolute(folder));

  opencue::Layer analyse;
  analyse.name = "analyse";
  analyse.command = base + " --press-only";
  analyse.range = std::to_string(graph.frames.front());
  analyse.chunk = 1;
  job.layers.push_back(analyse);
  std::string render_command = base + " --skip-press --frames " + kChunkFrames;
  if (threads > 1) render_command += " --threads " + std::to_string(threads);
  for (const opencue::Layer& layer : render_layers(graph.frames, chunk, render_command)) {
    job.layers.push_back(layer);
    job.depends.push_back({layer.name, "analyse"});
  }

  std::string xml;
  try {
    xml = opencue::write_spec(job);
  } catch (const std::invalid_argument& e) {
    throw Error({out_path, {}, "job"}, e.what());
  }
  write_file_atomic(out_path, xml);

  std::printf("wrote %s: OpenCue job '%s' (show %s, shot %s, user %s), frames %s\n",
              out_path.c_str(), job.name.c_str(), job.show.c_str(), job.shot.c_str(),
              job.user.c_str(), graph.text.c_str());
  for (const opencue::Layer& layer : job.layers) {
    const size_t frames = parse_frame_range(layer.range).size();
    const size_t tasks = (frames + layer.chunk - 1) / layer.chunk;
    std::printf("  layer %-9s frames %-12s %zu task%s of %d frame%s%s\n", layer.name.c_str(),
                layer.range.c_str(), tasks, tasks == 1 ? "" : "s", layer.chunk,
                layer.chunk == 1 ? "" : "s", layer.name == "analyse" ? " (the analyses)" : ", after analyse");
  }
  return 0;
}

}  // namespace

Command farm_command() {
  return {"farm", "an OpenCue job that renders a mien-render graph in chunks", run_farm, kUsage};
}

}  // namespace mien::cli
