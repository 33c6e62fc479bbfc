// Node graphs for mien-render: the JSON file format of docs/formats.md ("mien-render-graph",
// version 1), read and checked before anything is loaded or rendered.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mien::render {

struct GraphNode {
  enum class Kind { read, write, effect };
  Kind kind = Kind::effect;
  std::string name;
  std::string path;                       // read and write: the sequence pattern
  // read: what a frame before the first on disk / after the last is: "hold" (that first or
  // last frame, the default, as Nuke's and Natron's Read), "black" (transparent black over
  // its region) or "error" (the render of that frame fails naming the node and the frame).
  std::string before = "hold", after = "hold";
  std::string pixel_type = "float";       // write: "float" or "half"
  std::string plugin;                     // effect: identifier
  std::optional<unsigned> major_version;  // effect: required major version
  std::string context;                    // effect: "filter", "general" or "" (choose)
  std::map<std::string, std::string> inputs;  // clip name -> node name ("Source" for write)
  nlohmann::json params = nlohmann::json::object();
  // effect: push buttons pressed, in order, before rendering (an "Analyse" button, say)
  std::vector<std::string> press;
};

struct Graph {
  std::string file;
  std::vector<int> frames;  // ascending
  double frame_rate = 24.0;
  std::vector<GraphNode> nodes;  // in file order
  const GraphNode* find(const std::string& name) const;
};

// Throws mien::Error naming the file and the field at fault.
Graph load_graph(const std::string& path);
Graph parse_graph(const nlohmann::json& document, const std::string& file);

// Before any frame is written: refuses (mien::Error naming the write node and the file) a
// write node whose frames over `frames` would replace a read node's frames over the graph's
// range (the same file by device and inode, however spelt: `./src/../src/`, a symlinked
// folder), or another write node's frames.
void check_graph_outputs(const Graph& graph, const std::vector<int>& frames);

// The most effect nodes a path from a read node to a write node may hold (docs/formats.md).
constexpr int kMaxGraphDepth = 1000;

// Nodes ordered so that every node comes after its inputs (the file's order otherwise).
std::vector<const GraphNode*> evaluation_order(const Graph& graph);

}  // namespace mien::render
