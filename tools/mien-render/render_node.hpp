// One graph node as the renderer holds it: a sequence read or write, or an effect
// instance with its connected inputs and what it declared about itself.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "graph.hpp"
#include "host_objects.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"
#include "plugin_cache.hpp"

namespace mien::render {

// The frame every image belongs to: the display window and pixel aspect of the first read
// node's first frame (or 1920 x 1080 square pixels when the graph reads nothing).
struct ProjectFormat {
  Rect display{0, 0, 1920, 1080};
  float pixel_aspect = 1.0f;
};

struct RenderNode {
  const GraphNode* graph = nullptr;
  // Read and write nodes.
  std::unique_ptr<FrameSequence> sequence;
  std::set<int> file_frames;  // read nodes: the frames on disk
  // Read nodes: the first frame's display window; every frame must share its size (one
  // sequence is one shot, as the command line holds it).
  Rect display;
  // Effects.
  Plugin* plugin = nullptr;
  std::string context;
  std::unique_ptr<Effect> instance;
  bool multi_resolution = true;
  bool supports_tiles = true;
  bool temporal = false;
  std::string thread_safety = kOfxImageEffectRenderInstanceSafe;
  int sequential = 0;
  // Components (4, 3 or 1) of each connected clip and of Output, as the clip preferences
  // settled them: images cross the plug-in's boundary mapped to these.
  std::map<std::string, int> clip_components;
  // Every node but a writer: what its output is.
  std::string premultiplication = kOfxImageOpaque;
  double pixel_aspect = 1.0;
  OfxRangeD frame_range{0, 0};
  // Inputs by clip name ("Source" for a writer).
  std::map<std::string, RenderNode*> inputs;
  // The clips of other nodes this one is connected to, and whether any of them belongs to a
  // temporal effect (which may read this node's image of a frame more than once).
  int consumers = 0;
  bool read_by_temporal = false;

  // "node 'name' (identifier 1.0)" for effects, "node 'name'" otherwise.
  std::string label() const;
};

// Read nodes: the frame on disk that stands for `time`. `black` when the node's before/after
// rule makes it transparent black over that frame's region; nullopt at a time between two
// whole frames (no image, as the specification allows). Throws mien::Error naming the node,
// the frame and the file for a frame missing inside the sequence (a hole is never guessed)
// and for one outside it under the "error" rule.
struct ReadFrame {
  int frame = 0;
  bool black = false;
};
std::optional<ReadFrame> read_frame_at(const RenderNode& node, double time);

void setup_read(RenderNode& node, const std::string& graph_file);
void setup_write(RenderNode& node);
// Creates the instance: context, clips and their connections, parameters from the graph,
// the create-instance and clip-preferences actions. Throws mien::Error naming the node.
void setup_effect(RenderNode& node, PluginCache& plugins, const ProjectFormat& project,
                  const Graph& graph, ClipSource* source);

}  // namespace mien::render
