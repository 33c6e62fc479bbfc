// Renders a node graph frame by frame. Each output frame is pulled through the graph on
// its own (a node's inputs are rendered at every frame it declared it needs, then the node
// itself), so a frame's pixels depend only on the graph and the files it reads: a chunk of
// the range gives the same frames as the whole range. Frames render concurrently on
// --threads workers, within what each plug-in declared about its thread safety.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "graph.hpp"
#include "plugin_cache.hpp"
#include "render_node.hpp"

namespace mien::render {

struct RenderOptions {
  unsigned threads = 1;
  int proxy_factor = 1;     // render scale 1 / proxy_factor
  bool keep_going = false;  // render the other frames after one fails
  // The graph's "press" buttons (analyses) are pressed in prepare() unless this is off: a farm
  // runs them once (--press-only), then renders chunks without them (--skip-press).
  bool press = true;
  bool progress = true;     // frame counter on a terminal
  // Tiles: render each frame of a plug-in that supports tiles as render windows of at most
  // tile_width × tile_height pixels, each into an output image of just that window, as
  // tiling hosts do (0: one window over the whole region of definition).
  int tile_width = 0, tile_height = 0;
  // --emulate rod-in-pixels: clipGetRegionOfDefinition answers in pixels at the render scale,
  // as MLT's melt does, not in canonical coordinates.
  bool rod_in_pixels = false;
  // --emulate instance-per-frame: every effect's instance is destroyed after each frame and
  // created again for the next, as MLT's melt does (frames then render one at a time).
  bool instance_per_frame = false;
};

class Renderer : public ClipSource {
 public:
  Renderer(const Graph& graph, PluginCache& plugins, RenderOptions options);
  ~Renderer() override;

  // Sets up every node; throws mien::Error naming the node (and the plug-in's message).
  void prepare();
  // Renders `frames` (a subset of the graph's). Prints each failure as
  // "mien-render: error: frame F: node 'N' (plugin): message" and returns how many failed.
  int render(const std::vector<int>& frames);

  OfxStatus get_image(Effect& instance, const std::string& clip, double time,
                      OfxPropertySetHandle* image) override;
  OfxStatus region_of_definition(Effect& instance, const std::string& clip, double time,
                                 OfxRectD* rod) override;

 private:
  struct Job;
  struct RenderCall;
  using ImagePtr = std::shared_ptr<HostImage>;

  void render_frame(int frame);
  // Every write node's image of `frame`, in memory.
  void render_writes(int frame, Job& job, std::vector<std::pair<RenderNode*, Image>>& outputs);
  ImagePtr evaluate(RenderNode& node, double time, int factor, Job& job);
  ImagePtr render_effect(RenderNode& node, double time, int factor, Job& job);
  OfxRectD region(RenderNode& node, double time, int factor, Job& job);
  // A consumer of `input` has rendered its image of (time, factor): the last one drops it
  // from the frame's cache.
  void release_use(Job& job, const RenderNode& input, double time, int factor);
  void warn_if_unseen(const RenderNode& node, const HostImage& image, const std::string& path,
                      int frame);
  // release_use() for each input of a (non-temporal) effect that has rendered at `time`.
  void release_inputs(const RenderNode& node, double time, int factor, Job& job);
  void note_range_beyond(const RenderNode& node) const;
  void sequence_action(RenderNode& node, const char* action, double first, double last);
  // Runs `render_one` for each of `frames` on `threads` threads; how many failed.
  int render_frames(const std::vector<int>& frames, unsigned threads,
                    const std::function<void(int frame)>& render_one);
  void destroy_instance(RenderNode& node);
  // --emulate instance-per-frame: frame by frame, each in instances of its own.
  void render_in_fresh_instances(int frame);
  // The graph's "press": instance-changed actions for each push button, as a user's click.
  void press_buttons(RenderNode& node);
  RenderNode& node_of(const Effect& instance);

  const Graph& graph_;
  PluginCache& plugins_;
  RenderOptions options_;
  ProjectFormat project_;
  std::vector<std::unique_ptr<RenderNode>> nodes_;  // in evaluation order
  std::map<const Effect*, RenderNode*> by_instance_;
  std::mutex calls_mutex_;
  std::set<std::pair<const RenderNode*, int>>
      warned_unseen_;               // warn_if_unseen(), under calls_mutex_
  std::vector<RenderCall*> calls_;  // render actions running now
  const Effect* pressing_ = nullptr;  // instance in a user-edited instance change (may fetch)
  bool sequential_ = false;
  bool rendered_in_instances_ = false;  // --emulate instance-per-frame: prepare()'s are used
};

}  // namespace mien::render
