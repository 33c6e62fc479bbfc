#include "graph.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/output_check.hpp"

namespace mien::render {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSchema = "mien-render-graph";
constexpr int kVersion = 1;
constexpr int kMaxJsonDepth = 64;  // as the sidecars' readers (docs/reliability.md)

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& what) {
  throw Error({file, std::nullopt, field}, what);
}

std::string text_field(const nlohmann::json& object, const char* key, const std::string& file,
                       const std::string& where) {
  const auto& value = object.at(key);
  if (!value.is_string() || value.get<std::string>().empty())
    fail(file, where + "." + key, "must be a non-empty string");
  return value.get<std::string>();
}

GraphNode parse_node(const nlohmann::json& item, size_t index, const std::string& file) {
  std::string where = "nodes[" + std::to_string(index) + "]";
  if (!item.is_object()) fail(file, where, "must be an object");
  if (!item.contains("name")) fail(file, where, "has no \"name\"");
  GraphNode node;
  node.name = text_field(item, "name", file, where);
  where = "node '" + node.name + "'";
  const int kinds = item.contains("read") + item.contains("write") + item.contains("plugin");
  if (kinds != 1) fail(file, where, "needs exactly one of \"read\", \"write\" or \"plugin\"");
  std::set<std::string> allowed{"name"};
  if (item.contains("read")) {
    node.kind = GraphNode::Kind::read;
    node.path = text_field(item, "read", file, where);
    for (auto [key, value] : {std::pair{"before", &node.before}, std::pair{"after", &node.after}}) {
      if (!item.contains(key)) continue;
      *value = text_field(item, key, file, where);
      if (*value != "hold" && *value != "black" && *value != "error")
        fail(file, where + "." + key, "must be \"hold\", \"black\" or \"error\"");
    }
    allowed.insert({"read", "before", "after"});
  } else if (item.contains("write")) {
    node.kind = GraphNode::Kind::write;
    node.path = text_field(item, "write", file, where);
    if (!item.contains("input")) fail(file, where, "a write node needs \"input\"");
    node.inputs["Source"] = text_field(item, "input", file, where);
    if (item.contains("pixel_type")) {
      node.pixel_type = text_field(item, "pixel_type", file, where);
      if (node.pixel_type != "float" && node.pixel_type != "half")
        fail(file, where + ".pixel_type", "must be \"float\" or \"half\"");
    }
    allowed.insert({"write", "input", "pixel_type"});
  } else {
    node.kind = GraphNode::Kind::effect;
    node.plugin = text_field(item, "plugin", file, where);
    if (item.contains("version")) {
      const auto& v = item.at("version");
      if (!v.is_number_unsigned()) fail(file, where + ".version", "must be a major version number");
      node.major_version = v.get<unsigned>();
    }
    if (item.contains("context")) {
      node.context = text_field(item, "context", file, where);
      if (node.context != "filter" && node.context != "general")
        fail(file, where + ".context", "must be \"filter\" or \"general\"");
    }
    if (item.contains("inputs")) {
      const auto& inputs = item.at("inputs");
      if (!inputs.is_object()) fail(file, where + ".inputs", "must map clip names to node names");
      for (const auto& [clip, source] : inputs.items()) {
        if (!source.is_string()) fail(file, where + ".inputs." + clip, "must be a node name");
        node.inputs[clip] = source.get<std::string>();
      }
    }
    if (item.contains("params")) {
      node.params = item.at("params");
      if (!node.params.is_object()) fail(file, where + ".params", "must be an object");
    }
    if (item.contains("press")) {
      const auto& press = item.at("press");
      if (!press.is_array()) fail(file, where + ".press", "must be an array of push button names");
      for (const auto& button : press) {
        if (!button.is_string()) fail(file, where + ".press", "must be an array of push button names");
        node.press.push_back(button.get<std::string>());
      }
    }
    allowed.insert({"plugin", "version", "context", "inputs", "params", "press"});
  }
  for (const auto& [key, value] : item.items())
    if (!allowed.count(key)) fail(file, where + "." + key, "unknown field");
  return node;
}

}  // namespace

const GraphNode* Graph::find(const std::string& name) const {
  for (const auto& node : nodes)
    if (node.name == name) return &node;
  return nullptr;
}

Graph parse_graph(const nlohmann::json& document, const std::string& file) {
  if (!document.is_object()) fail(file, "", "a graph file is a JSON object");
  if (!document.contains("schema") || document.at("schema") != kSchema)
    fail(file, "schema", std::string("must be \"") + kSchema + "\"");
  if (!document.contains("version") || document.at("version") != kVersion)
    fail(file, "version", "must be " + std::to_string(kVersion) + " (the version this program reads)");
  for (const auto& [key, value] : document.items())
    if (key != "schema" && key != "version" && key != "frames" && key != "frame_rate" &&
        key != "nodes")
      fail(file, key, "unknown field");
  Graph graph;
  graph.file = file;
  if (!document.contains("frames") || !document.at("frames").is_string())
    fail(file, "frames", "must be a frame range such as \"1001-1100\"");
  try {
    graph.frames = parse_frame_range(document.at("frames").get<std::string>());
  } catch (const Error& e) {
    fail(file, "frames", e.message());
  }
  if (graph.frames.empty()) fail(file, "frames", "holds no frame");
  if (document.contains("frame_rate")) {
    const auto& rate = document.at("frame_rate");
    if (!rate.is_number() || rate.get<double>() <= 0) fail(file, "frame_rate", "must be positive");
    graph.frame_rate = rate.get<double>();
  }
  if (!document.contains("nodes") || !document.at("nodes").is_array() ||
      document.at("nodes").empty())
    fail(file, "nodes", "must be a non-empty array");
  const auto& nodes = document.at("nodes");
  for (size_t i = 0; i < nodes.size(); ++i) {
    GraphNode node = parse_node(nodes[i], i, file);
    if (graph.find(node.name)) fail(file, "node '" + node.name + "'", "the name is used twice");
    graph.nodes.push_back(std::move(node));
  }
  bool any_writer = false;
  for (const auto& node : graph.nodes) {
    any_writer |= node.kind == GraphNode::Kind::write;
    for (const auto& [clip, source] : node.inputs) {
      const GraphNode* input = graph.find(source);
      const std::string where = "node '" + node.name + "'.inputs." + clip;
      if (!input) fail(file, where, "no node is named '" + source + "'");
      if (input->kind == GraphNode::Kind::write)
        fail(file, where, "'" + source + "' is a write node, which has no output");
    }
  }
  if (!any_writer) fail(file, "nodes", "no write node: nothing would be rendered");
  // Rendering a node evaluates its inputs first, one call deeper per node of the longest
  // chain: the limit bounds that depth (the render threads' stacks are sized for it).
  std::map<const GraphNode*, int> depth;
  for (const GraphNode* node : evaluation_order(graph)) {  // throws on a cycle
    int& d = depth[node];
    for (const auto& [clip, source] : node->inputs)
      d = std::max(d, depth.at(graph.find(source)) + 1);
    if (node->kind == GraphNode::Kind::effect && d > kMaxGraphDepth)
      fail(file, "node '" + node->name + "'",
           "lies more than " + std::to_string(kMaxGraphDepth) +
               " nodes downstream of a read node: split the graph into several renders");
  }
  return graph;
}

Graph load_graph(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) fail(path, "", "is a folder, not a graph file");
  std::ifstream in(path);
  if (!in) fail(path, "", "cannot open the graph file");
  // Nesting is limited while parsing: walking or freeing a document nested 300,000 deep
  // recurses that deep. A graph needs 5 levels (a parameter's list of values).
  const nlohmann::json::parser_callback_t limit_depth =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
        using Event = nlohmann::json::parse_event_t;
        if (depth >= kMaxJsonDepth && (event == Event::object_start || event == Event::array_start))
          fail(path, "",
               "nests objects and lists deeper than " + std::to_string(kMaxJsonDepth) +
                   " levels: not a graph file");
        return true;
      };
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in, limit_depth);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    fail(path, "", std::string("not valid JSON: ") + e.what());
  }
  return parse_graph(document, path);
}

namespace {

// The frames of a read or write node over `frames`; a bad pattern names the node, as the
// host's setup would.
std::vector<std::string> node_frames(const Graph& graph, const GraphNode& node,
                                     const std::vector<int>& frames) {
  const char* kind = node.kind == GraphNode::Kind::read ? "read" : "write";
  try {
    return sequence_paths(FrameSequence(node.path), frames);
  } catch (const Error& error) {
    throw Error({graph.file, std::nullopt, "node '" + node.name + "'." + kind}, error.message());
  }
}

}  // namespace

void check_graph_outputs(const Graph& graph, const std::vector<int>& frames) {
  std::vector<std::string> inputs;
  for (const GraphNode& node : graph.nodes)
    if (node.kind == GraphNode::Kind::read) {
      // Any frame of the range: a retime reads frames other than the one it renders.
      const std::vector<std::string> paths = node_frames(graph, node, graph.frames);
      inputs.insert(inputs.end(), paths.begin(), paths.end());
    }
  std::map<std::string, const GraphNode*> written;  // each output file, as the system names it
  for (const GraphNode& node : graph.nodes) {
    if (node.kind != GraphNode::Kind::write) continue;
    const std::string where = "node '" + node.name + "'.write";
    const std::vector<std::string> paths = node_frames(graph, node, frames);
    // A folder the host will make holds no input; one that exists may hold one under any name.
    std::error_code failed;
    if (const fs::path folder = fs::path(node.path).parent_path();
        folder.empty() || fs::is_directory(folder, failed)) {
      try {
        check_outputs(inputs, paths);
      } catch (const Error& error) {
        throw Error({graph.file, {}, where}, "write node '" + node.name + "': " +
                                                 error.context().file + " " + error.message());
      }
    }
    for (const std::string& path : paths) {
      // Links followed where the path exists, the rest normalised: two spellings of one file
      // are one key.
      fs::path resolved = fs::absolute(path, failed);
      if (!failed) resolved = fs::weakly_canonical(resolved, failed);
      const auto [other, fresh] = written.emplace(failed ? path : resolved.string(), &node);
      if (!fresh && other->second != &node)
        throw Error({graph.file, {}, where},
                    "write node '" + node.name + "': " + path + " is also written by write node '" +
                        other->second->name + "': give two outputs two names");
    }
  }
}

std::vector<const GraphNode*> evaluation_order(const Graph& graph) {
  // Depth first, with a stack of its own: a file sets the graph's depth, so the walk must not
  // recurse once per node (a chain of 6,000 nodes overflowed the thread's stack).
  std::vector<const GraphNode*> order;
  std::map<std::string, int> state;  // 1 visiting, 2 done
  struct Visit {
    const GraphNode* node;
    std::map<std::string, std::string>::const_iterator next_input;
  };
  for (const auto& root : graph.nodes) {
    if (state[root.name] == 2) continue;
    std::vector<Visit> stack{{&root, root.inputs.begin()}};
    state[root.name] = 1;
    while (!stack.empty()) {
      Visit& top = stack.back();
      if (top.next_input == top.node->inputs.end()) {
        state[top.node->name] = 2;
        order.push_back(top.node);
        stack.pop_back();
        continue;
      }
      const GraphNode& input = *graph.find((top.next_input++)->second);
      int& s = state[input.name];
      if (s == 1) fail(graph.file, "node '" + input.name + "'", "is part of a cycle");
      if (s == 2) continue;
      s = 1;
      stack.push_back({&input, input.inputs.begin()});
    }
  }
  return order;
}

}  // namespace mien::render
