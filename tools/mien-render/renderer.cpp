#include "renderer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <thread>
#include <tuple>

#include "action_context.hpp"
#include "mien/base/error.hpp"
#include "mien/base/option_table.hpp"
#include "render_thread.hpp"
#include "sequence_io.hpp"

namespace mien::render {

// What one output frame has rendered so far, by (node, time, scale factor).
struct Renderer::Job {
  int frame = 0;
  std::map<std::tuple<const RenderNode*, double, int>, ImagePtr> images;
  std::map<std::tuple<const RenderNode*, double, int>, OfxRectD> regions;
  std::map<std::tuple<const RenderNode*, double, int>, int> uses;  // consumers that rendered
};

// A render action in progress: its output and the input images it declared it needs.
struct Renderer::RenderCall {
  Effect* instance = nullptr;
  double time = 0;
  int factor = 1;  // the inputs' scale factor
  ImagePtr output;
  OfxRectD output_region{0, 0, 0, 0};
  std::map<std::pair<std::string, double>, std::pair<ImagePtr, OfxRectD>> inputs;
};

namespace {

thread_local void* t_job = nullptr;  // the Job of the frame this thread renders
thread_local void* t_call = nullptr;

// `window` cut into tiles of at most width × height pixels, bottom row first (0: the whole).
std::vector<OfxRectI> tiles_of(const OfxRectI& window, int width, int height) {
  if (width <= 0 || height <= 0) return {window};
  std::vector<OfxRectI> tiles;
  for (int y = window.y1; y < window.y2; y += height)
    for (int x = window.x1; x < window.x2; x += width)
      tiles.push_back({x, y, std::min(x + width, window.x2), std::min(y + height, window.y2)});
  if (tiles.empty()) tiles.push_back(window);  // an empty window still renders once
  return tiles;
}

[[noreturn]] void fail(const RenderNode& node, double time, const std::string& what) {
  throw Error({"", static_cast<int>(std::lround(time)), ""}, node.label() + ": " + what);
}

// A read node's frame of another size or pixel aspect than its first frame's would be composed
// into the first frame's project at the wrong place and size: the frame fails, naming the file.
void require_sequence_frame(const RenderNode& node, const ImageHeader& header,
                            const std::string& path, int frame) {
  const Rect& d = header.display_window;
  if (d.width != node.display.width || d.height != node.display.height ||
      header.pixel_aspect != node.pixel_aspect)
    throw Error({path, frame, ""},
                "node '" + node.graph->name + "': the frame is " + std::to_string(d.width) + "x" +
                    std::to_string(d.height) + " (pixel aspect " +
                    format_option_number(header.pixel_aspect) + "), the sequence's first frame " +
                    std::to_string(node.display.width) + "x" + std::to_string(node.display.height) +
                    " (pixel aspect " + format_option_number(node.pixel_aspect) +
                    "): one read node is one shot");
}

OfxRectD unite(const OfxRectD& a, const OfxRectD& b) {
  if (a.x2 <= a.x1 || a.y2 <= a.y1) return b;
  if (b.x2 <= b.x1 || b.y2 <= b.y1) return a;
  return {std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2)};
}

bool is_infinite(const OfxRectD& r) {
  return r.x1 <= kOfxFlagInfiniteMin || r.y1 <= kOfxFlagInfiniteMin ||
         r.x2 >= kOfxFlagInfiniteMax || r.y2 >= kOfxFlagInfiniteMax;
}

bool accepted(OfxStatus status) { return status == kOfxStatOK || status == kOfxStatReplyDefault; }

// The largest image this host allocates: 65,536 pixels on a side, 2^28 pixels in all (4 GiB of
// float RGBA), within 2^30 pixels of the frame's origin (an int pixel coordinate at any scale).
constexpr double kMaxRegionSide = 65536, kMaxRegionPixels = 268435456,
                 kMaxRegionCoordinate = 1073741824;

// A plug-in's region of definition before anything is allocated from it: a region that is not
// a number, inverted, or larger than an image this host makes fails the frame, naming the node
// (it would otherwise cast NaN to int or ask for terabytes).
void check_region(const RenderNode& node, double time, const OfxRectD& r, double pixel_aspect,
                  int factor) {
  char text[200];
  std::snprintf(text, sizeof text, "(%g, %g)-(%g, %g)", r.x1, r.y1, r.x2, r.y2);
  const std::string region = text;
  for (const double v : {r.x1, r.y1, r.x2, r.y2}) {
    if (!std::isfinite(v))
      fail(node, time, "its region of definition " + region + " is not a finite rectangle");
    if (std::fabs(v) > kMaxRegionCoordinate)
      fail(node, time,
           "its region of definition " + region +
               " lies beyond 2^30 pixels from the frame's origin");
  }
  if (r.x2 < r.x1 || r.y2 < r.y1)
    fail(node, time, "its region of definition " + region + " is inverted");
  const double width = (r.x2 - r.x1) / pixel_aspect / factor, height = (r.y2 - r.y1) / factor;
  if (width > kMaxRegionSide || height > kMaxRegionSide || width * height > kMaxRegionPixels) {
    std::snprintf(text, sizeof text, "%.0f x %.0f pixels", std::ceil(width), std::ceil(height));
    fail(node, time,
         "its region of definition " + region + " is " + text +
             ", larger than this host renders (65536 on a side, 268435456 pixels)");
  }
}

}  // namespace

Renderer::Renderer(const Graph& graph, PluginCache& plugins, RenderOptions options)
    : graph_(graph), plugins_(plugins), options_(options) {}

Renderer::~Renderer() {
  for (auto& node : nodes_) destroy_instance(*node);
}

void Renderer::destroy_instance(RenderNode& node) {
  if (!node.instance) return;
  {
    ActionScope scope(node.instance.get(), kOfxActionDestroyInstance, std::nullopt);
    node.plugin->call(kOfxActionDestroyInstance, node.instance->handle(), nullptr, nullptr);
  }
  by_instance_.erase(node.instance.get());
  node.instance.reset();
}

RenderNode& Renderer::node_of(const Effect& instance) {
  if (auto it = by_instance_.find(&instance); it != by_instance_.end()) return *it->second;
  // An instance still in its set-up (prepare() indexes it after): its create-instance and
  // clip announcements may already ask for regions and images (openfx-misc's Transform
  // centres itself on Source's region when Source is connected).
  for (auto& node : nodes_)
    if (node->instance.get() == &instance) return *node;
  throw std::out_of_range("mien-render: an effect instance of no node");
}

void Renderer::prepare() {
  std::map<std::string, RenderNode*> by_name;
  for (const GraphNode* g : evaluation_order(graph_)) {
    auto node = std::make_unique<RenderNode>();
    node->graph = g;
    for (const auto& [clip, source] : g->inputs) node->inputs[clip] = by_name.at(source);
    by_name[g->name] = node.get();
    nodes_.push_back(std::move(node));
  }
  // The project: the first read node's first frame.
  for (const GraphNode& g : graph_.nodes) {
    if (g.kind != GraphNode::Kind::read) continue;
    RenderNode& node = *by_name.at(g.name);
    setup_read(node, graph_.file);
    const ImageHeader header = read_image_header(node.sequence->path(*node.file_frames.begin()));
    project_.display = header.display_window;
    project_.pixel_aspect = header.pixel_aspect;
    break;
  }
  for (auto& node : nodes_) {
    switch (node->graph->kind) {
      case GraphNode::Kind::read:
        if (!node->sequence) setup_read(*node, graph_.file);
        note_range_beyond(*node);
        break;
      case GraphNode::Kind::write:
        setup_write(*node);
        break;
      case GraphNode::Kind::effect:
        setup_effect(*node, plugins_, project_, graph_, this);
        by_instance_[node->instance.get()] = node.get();
        if (options_.press) press_buttons(*node);
        if (node->sequential == 1) sequential_ = true;
        break;
    }
  }
  for (auto& node : nodes_)
    for (auto& [clip, input] : node->inputs) {
      ++input->consumers;
      input->read_by_temporal |= node->temporal;
    }
}

namespace {

// The read node at the end of the chain of main inputs (Source, the clip filters have and
// general effects are built around) upstream of `node`; nullptr when the chain ends at an
// effect without one (a generator).
const RenderNode* main_read_node(const RenderNode& node) {
  const RenderNode* at = &node;
  while (at->graph->kind == GraphNode::Kind::effect) {
    const auto source = at->inputs.find(kOfxImageEffectSimpleSourceClipName);
    if (source == at->inputs.end()) return nullptr;
    at = source->second;
  }
  return at->graph->kind == GraphNode::Kind::read ? at : nullptr;
}

bool has_other_channels(const ImageHeader& header) {
  return std::any_of(header.channels.begin(), header.channels.end(), is_other_channel);
}

}  // namespace

// A frame whose data window lies entirely outside its display window renders, but none of
// it is seen: most likely a plate rendered with a wrong data window. Said once per frame.
void Renderer::warn_if_unseen(const RenderNode& node, const HostImage& image,
                              const std::string& path, int frame) {
  const OfxRectI& b = image.bounds;  // from the display window's corner (sequence_io.hpp)
  if (overlaps({b.x1, b.y1, b.x2 - b.x1, b.y2 - b.y1},
               {0, 0, node.display.width, node.display.height}))
    return;
  std::lock_guard<std::mutex> lock(calls_mutex_);
  if (!warned_unseen_.insert({&node, frame}).second) return;
  std::fprintf(stderr,
               "mien-render: warning: frame %d: node '%s': %s: its data window lies entirely "
               "outside its display window: nothing of it is seen\n",
               frame, node.graph->name.c_str(), path.c_str());
}

// An image is kept for the frame only while a node that reads it has still to render, so a
// frame's memory follows the graph's width rather than its length (a chain of 1,000 nodes
// held 1,000 images). An image read by a temporal effect, or asked for outside the counted
// uses (an identity's other time, an undeclared frame), stays for the whole frame: dropping
// less than possible costs memory, never a wrong pixel.
void Renderer::release_inputs(const RenderNode& node, double time, int factor, Job& job) {
  if (node.temporal) return;  // its inputs are kept (read_by_temporal)
  for (const auto& [clip, input] : node.inputs) release_use(job, *input, time, factor);
}

void Renderer::release_use(Job& job, const RenderNode& input, double time, int factor) {
  if (input.read_by_temporal) return;
  const auto key = std::make_tuple(&input, time, factor);
  if (++job.uses[key] == input.consumers) job.images.erase(key);
}

// A render range past a read node's sequence is held or black there, as Nuke's and Natron's
// Read do; a farm range that missed the shot is then said once, not only seen in the frames.
void Renderer::note_range_beyond(const RenderNode& node) const {
  const int first = *node.file_frames.begin(), last = *node.file_frames.rbegin();
  const int from = graph_.frames.front(), to = graph_.frames.back();
  auto note = [&](int a, int b, const char* side, const std::string& rule) {
    if (rule == "error") return;  // the frames fail, naming the node
    std::fprintf(
        stderr,
        "mien-render: note: node '%s': frames %d-%d of the range are %s its sequence (%d-%d): %s\n",
        node.graph->name.c_str(), a, b, side, first, last, rule == "hold" ? "held" : "black");
  };
  if (from < first) note(from, std::min(to, first - 1), "before", node.graph->before);
  if (to > last) note(std::max(from, last + 1), to, "after", node.graph->after);
}

void Renderer::sequence_action(RenderNode& node, const char* action, double first, double last) {
  PropertySet in;
  const double scale = 1.0 / options_.proxy_factor;
  in.set_double(kOfxImageEffectPropFrameRange, {first, last});
  in.set_double(kOfxImageEffectPropFrameStep, {1.0});
  in.set_int(kOfxPropIsInteractive, {0});
  in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
  in.set_int(kOfxImageEffectPropSequentialRenderStatus, {sequential_ || options_.threads == 1});
  in.set_int(kOfxImageEffectPropInteractiveRenderStatus, {0});
  ActionScope scope(node.instance.get(), action, first);
  const OfxStatus status = node.plugin->call(action, node.instance->handle(), in.handle(), nullptr);
  if (!accepted(status))
    fail(node, first, std::string(action) + " failed: " +
                          failure_text(node.instance.get(), scope.context(), status));
}

void Renderer::press_buttons(RenderNode& node) {
  Effect& instance = *node.instance;
  const double scale = 1.0 / options_.proxy_factor;
  const double time = graph_.frames.front();
  for (const std::string& button : node.graph->press) {
    Param* param = instance.params().find(button);
    if (!param || param->type() != kOfxParamTypePushButton)
      fail(node, time, "\"press\": '" + button + "' is not a push button of the plug-in");
    // Images may be fetched in a user-edited instance change: they are rendered on demand.
    Job job;
    job.frame = static_cast<int>(time);
    t_job = &job;
    pressing_ = &instance;
    struct Reset {
      const Effect** pressing;
      ~Reset() {
        t_job = nullptr;
        *pressing = nullptr;
      }
    } reset{&pressing_};
    PropertySet bracket;
    bracket.set_string(kOfxPropChangeReason, {kOfxChangeUserEdited});
    PropertySet in;
    in.set_string(kOfxPropType, {kOfxTypeParameter});
    in.set_string(kOfxPropName, {button});
    in.set_string(kOfxPropChangeReason, {kOfxChangeUserEdited});
    in.set_double(kOfxPropTime, {time});
    in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
    for (auto [action, args] : {std::pair{kOfxActionBeginInstanceChanged, &bracket},
                                std::pair{kOfxActionInstanceChanged, &in},
                                std::pair{kOfxActionEndInstanceChanged, &bracket}}) {
      ActionScope scope(&instance, action, time);
      const OfxStatus status = node.plugin->call(action, instance.handle(), args->handle(), nullptr);
      if (status != kOfxStatOK && status != kOfxStatReplyDefault)
        fail(node, time, std::string("pressing '") + button + "' failed: " +
                             failure_text(&instance, scope.context(), status));
    }
  }
}

int Renderer::render(const std::vector<int>& frames) {
  if (frames.empty()) return 0;
  unsigned threads = std::max(1u, options_.threads);
  if (sequential_ && threads > 1) {
    std::fprintf(stderr, "mien-render: a plug-in needs sequential rendering: 1 thread\n");
    threads = 1;
  }
  if (options_.instance_per_frame)  // one instance per frame, one frame at a time
    return render_frames(frames, 1, [this](int frame) { render_in_fresh_instances(frame); });
  for (auto& node : nodes_)
    if (node->instance)
      sequence_action(*node, kOfxImageEffectActionBeginSequenceRender, frames.front(), frames.back());
  const int failed = render_frames(frames, threads, [this](int frame) { render_frame(frame); });
  for (auto& node : nodes_)
    if (node->instance)
      sequence_action(*node, kOfxImageEffectActionEndSequenceRender, frames.front(), frames.back());
  return failed;
}

void Renderer::render_in_fresh_instances(int frame) {
  // prepare()'s instances for the first frame, fresh ones for every other (also after a
  // frame whose set-up failed: its nodes may have no instance).
  for (auto& node : nodes_) {
    if (node->graph->kind != GraphNode::Kind::effect) continue;
    if (rendered_in_instances_) {
      destroy_instance(*node);
      setup_effect(*node, plugins_, project_, graph_, this);
      by_instance_[node->instance.get()] = node.get();
    }
  }
  rendered_in_instances_ = true;
  for (auto& node : nodes_)
    if (node->instance)
      sequence_action(*node, kOfxImageEffectActionBeginSequenceRender, frame, frame);
  render_frame(frame);
  for (auto& node : nodes_)
    if (node->instance)
      sequence_action(*node, kOfxImageEffectActionEndSequenceRender, frame, frame);
}

int Renderer::render_frames(const std::vector<int>& frames, unsigned threads,
                            const std::function<void(int frame)>& render_one) {
  std::atomic<size_t> next{0};
  std::atomic<int> failed{0};
  std::atomic<int> done{0};
  std::mutex report_mutex;
  const bool terminal = options_.progress && isatty(STDERR_FILENO);
  auto worker = [&] {
    for (;;) {
      if (failed && !options_.keep_going) return;
      const size_t i = next++;
      if (i >= frames.size()) return;
      try {
        render_one(frames[i]);
      } catch (const std::exception& e) {
        ++failed;
        std::lock_guard<std::mutex> lock(report_mutex);
        std::fprintf(stderr, "%smien-render: error: %s\n", terminal ? "\n" : "", e.what());
      }
      const int count = ++done;
      if (terminal) {
        std::lock_guard<std::mutex> lock(report_mutex);
        std::fprintf(stderr, "\rmien-render: %d/%zu frames", count, frames.size());
        std::fflush(stderr);
      }
    }
  };
  {
    // Every frame renders on a RenderThread, whose stack holds the deepest graph (the main
    // thread's may be smaller); the threads are joined at the end of the block.
    std::vector<std::unique_ptr<RenderThread>> workers;
    for (unsigned t = 0; t < threads; ++t)
      workers.push_back(std::make_unique<RenderThread>(worker));
  }
  if (terminal) std::fprintf(stderr, "\n");
  return failed;
}

// Every write node's image is rendered before any file is written, so a frame that fails
// anywhere leaves no output file of that frame (and files are written atomically).
void Renderer::render_frame(int frame) {
  Job job;
  job.frame = frame;
  t_job = &job;
  struct Reset {
    ~Reset() { t_job = nullptr; }
  } reset;
  std::vector<std::pair<RenderNode*, Image>> outputs;
  try {
    render_writes(frame, job, outputs);
  } catch (const Error& e) {
    if (e.context().frame) throw;
    throw Error({"", frame, ""}, e.what());  // a read node's fault, named at this frame
  }
  for (auto& [node, image] : outputs) write_image(node->sequence->path(frame), image);
}

void Renderer::render_writes(int frame, Job& job,
                             std::vector<std::pair<RenderNode*, Image>>& outputs) {
  for (auto& node : nodes_) {
    if (node->graph->kind != GraphNode::Kind::write) continue;
    RenderNode& input = *node->inputs.at("Source");
    ImagePtr image = evaluate(input, frame, options_.proxy_factor, job);
    if (!image) fail(*node, frame, "its input '" + input.graph->name + "' has no image at this frame");
    const PixelType type = node->graph->pixel_type == "half" ? PixelType::half : PixelType::float32;
    // As the command line keeps a plate's channels: an image that is RGB, or opaque over an
    // RGB-only plate, is written RGB; the plate's other layers (Z, diffuse.R...) pass around
    // the graph, at full scale only (a proxy render is a preview of the colour).
    const RenderNode* plate = main_read_node(input);
    std::optional<ReadFrame> read;
    ImageHeader plate_header;
    try {  // the plate's frame at this time, when it has one (a time offset may read others)
      if (plate && (read = read_frame_at(*plate, frame)) && !read->black)
        plate_header = read_image_header(plate->sequence->path(read->frame));
    } catch (const Error&) {
      plate_header = {};  // none: RGBA, and no other layers
    }
    const bool rgb_only_plate =
        !plate_header.channels.empty() &&
        std::find(plate_header.channels.begin(), plate_header.channels.end(), "A") ==
            plate_header.channels.end();
    const bool alpha = input.graph->kind == GraphNode::Kind::read
                           ? !rgb_only_plate
                           : input.clip_components.at(kOfxImageEffectOutputClipName) != 3 &&
                                 !(input.premultiplication == kOfxImageOpaque && rgb_only_plate);
    Image file = file_image(*image, project_, options_.proxy_factor, type, alpha);
    release_use(job, input, frame, options_.proxy_factor);
    if (options_.proxy_factor == 1 && has_other_channels(plate_header))
      add_other_channels(file, read_image(plate->sequence->path(read->frame)));
    outputs.emplace_back(node.get(), std::move(file));
  }
}

Renderer::ImagePtr Renderer::evaluate(RenderNode& node, double time, int factor, Job& job) {
  const auto key = std::make_tuple(&node, time, factor);
  if (auto it = job.images.find(key); it != job.images.end()) return it->second;
  ImagePtr image;
  if (node.graph->kind == GraphNode::Kind::read) {
    if (const auto file = read_frame_at(node, time)) {
      ImageHeader header;
      image = read_frame(node.sequence->path(file->frame), "", &header);
      require_sequence_frame(node, header, node.sequence->path(file->frame), file->frame);
      warn_if_unseen(node, *image, node.sequence->path(file->frame), file->frame);
      if (factor > 1) image = downscale(*image, factor);
      if (file->black) std::fill(image->storage.begin(), image->storage.end(), 0.0f);
      image->unique_id = node.graph->name + "@" + std::to_string(file->frame) + "/" +
                         std::to_string(factor) + (file->black ? "/black" : "");
    }
  } else if (!node.multi_resolution && factor > 1) {
    // A plug-in that cannot render at other scales renders at full size; the host scales.
    ImagePtr full = evaluate(node, time, 1, job);
    if (full) image = downscale(*full, factor);
  } else {
    image = render_effect(node, time, factor, job);
  }
  job.images[key] = image;
  return image;
}

OfxRectD Renderer::region(RenderNode& node, double time, int factor, Job& job) {
  const auto key = std::make_tuple(&node, time, factor);
  if (auto it = job.regions.find(key); it != job.regions.end()) return it->second;
  OfxRectD rod{0, 0, 0, 0};
  if (node.graph->kind == GraphNode::Kind::read) {
    if (const auto file = read_frame_at(node, time)) {
      const std::string path = node.sequence->path(file->frame);
      const ImageHeader header = read_image_header(path);
      require_sequence_frame(node, header, path, file->frame);
      rod = canonical_region(header);
    }
  } else {
    // Default: the union of the connected inputs (the Source clip's, for a filter). An input
    // that has no frame at this time (a hole in a sequence) fails only a plug-in that takes
    // the default: one that states its own region may read other frames (a time offset).
    std::exception_ptr no_default;
    try {
      for (const auto& [clip, input] : node.inputs)
        rod = unite(rod, region(*input, time, factor, job));
    } catch (const Error&) {
      no_default = std::current_exception();
      rod = {0, 0, 0, 0};
    }
    if (node.inputs.empty())
      rod = {0, 0, project_.display.width * project_.pixel_aspect,
             static_cast<double>(project_.display.height)};
    const double scale = 1.0 / (node.multi_resolution ? factor : 1);
    PropertySet in, out;
    in.set_double(kOfxPropTime, {time});
    in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
    out.set_double(kOfxImageEffectPropRegionOfDefinition, {rod.x1, rod.y1, rod.x2, rod.y2});
    ActionScope scope(node.instance.get(), kOfxImageEffectActionGetRegionOfDefinition, time);
    const OfxStatus status = node.plugin->call(kOfxImageEffectActionGetRegionOfDefinition,
                                               node.instance->handle(), in.handle(), out.handle());
    if (!accepted(status))
      fail(node, time, "region of definition failed: " +
                           failure_text(node.instance.get(), scope.context(), status));
    if (status != kOfxStatOK && no_default) std::rethrow_exception(no_default);
    if (status == kOfxStatOK) {
      rod = {out.get_double(kOfxImageEffectPropRegionOfDefinition, 0, rod.x1),
             out.get_double(kOfxImageEffectPropRegionOfDefinition, 1, rod.y1),
             out.get_double(kOfxImageEffectPropRegionOfDefinition, 2, rod.x2),
             out.get_double(kOfxImageEffectPropRegionOfDefinition, 3, rod.y2)};
      // An unbounded region renders over the project's frame.
      if (is_infinite(rod))
        rod = {0, 0, project_.display.width * project_.pixel_aspect,
               static_cast<double>(project_.display.height)};
      check_region(node, time, rod, node.pixel_aspect, node.multi_resolution ? factor : 1);
    }
  }
  job.regions[key] = rod;
  return rod;
}

Renderer::ImagePtr Renderer::render_effect(RenderNode& node, double time, int factor, Job& job) {
  Effect& instance = *node.instance;
  const double scale = 1.0 / factor;
  RenderCall call;
  call.instance = &instance;
  call.time = time;
  call.factor = factor;

  // Frames needed from each input: asked only of plug-ins that declared temporal access;
  // the others get the frame being rendered, as specified.
  std::map<std::string, std::vector<double>> ranges;
  for (const auto& [clip, input] : node.inputs) ranges[clip] = {time, time};
  if (node.temporal && !node.inputs.empty()) {
    PropertySet in, out;
    in.set_double(kOfxPropTime, {time});
    for (const auto& [clip, input] : node.inputs)
      out.set_double("OfxImageClipPropFrameRange_" + clip, {time, time});
    ActionScope scope(&instance, kOfxImageEffectActionGetFramesNeeded, time);
    const OfxStatus status = node.plugin->call(kOfxImageEffectActionGetFramesNeeded,
                                               instance.handle(), in.handle(), out.handle());
    if (!accepted(status))
      fail(node, time, "frames needed failed: " + failure_text(&instance, scope.context(), status));
    for (const auto& [clip, input] : node.inputs)
      ranges[clip] = out.get_doubles("OfxImageClipPropFrameRange_" + clip);
  }
  for (const auto& [clip, input] : node.inputs) {
    const auto& r = ranges[clip];
    for (size_t k = 0; k + 1 < r.size(); k += 2) {
      const double first = std::ceil(std::min(r[k], r[k + 1]));
      const double last = std::floor(std::max(r[k], r[k + 1]));
      if (last - first > 10000) fail(node, time, "asks for more than 10000 frames of clip " + clip);
      for (double t = first; t <= last; t += 1) {
        ImagePtr image =
            map_components(evaluate(*input, t, factor, job), node.clip_components.at(clip));
        call.inputs[{clip, t}] = {image, region(*input, t, factor, job)};
      }
    }
  }

  const int output_components = node.clip_components.at(kOfxImageEffectOutputClipName);
  const OfxRectD rod = region(node, time, factor, job);
  const OfxRectI window = pixel_bounds(rod, scale, node.pixel_aspect);

  // Regions of interest: asked, as hosts do; this host always supplies whole inputs, which
  // covers any region of interest.
  if (!node.inputs.empty()) {
    PropertySet in, out;
    in.set_double(kOfxPropTime, {time});
    in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
    in.set_double(kOfxImageEffectPropRegionOfInterest, {rod.x1, rod.y1, rod.x2, rod.y2});
    for (const auto& [clip, input] : node.inputs)
      out.set_double("OfxImageClipPropRoI_" + clip, {rod.x1, rod.y1, rod.x2, rod.y2});
    ActionScope scope(&instance, kOfxImageEffectActionGetRegionsOfInterest, time);
    const OfxStatus status = node.plugin->call(kOfxImageEffectActionGetRegionsOfInterest,
                                               instance.handle(), in.handle(), out.handle());
    if (!accepted(status))
      fail(node, time, "regions of interest failed: " + failure_text(&instance, scope.context(), status));
  }

  // Identity: the plug-in names the clip (and time) to pass through unchanged.
  {
    PropertySet in, out;
    in.set_double(kOfxPropTime, {time});
    in.set_string(kOfxImageEffectPropFieldToRender, {kOfxImageFieldNone});
    in.set_int(kOfxImageEffectPropRenderWindow, {window.x1, window.y1, window.x2, window.y2});
    in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
    out.set_string(kOfxPropName, {""});
    out.set_double(kOfxPropTime, {time});
    ActionScope scope(&instance, kOfxImageEffectActionIsIdentity, time);
    const OfxStatus status = node.plugin->call(kOfxImageEffectActionIsIdentity, instance.handle(),
                                               in.handle(), out.handle());
    if (!accepted(status))
      fail(node, time, "is identity failed: " + failure_text(&instance, scope.context(), status));
    const std::string clip = out.get_string(kOfxPropName, 0, "");
    if (status == kOfxStatOK && !clip.empty()) {
      auto input = node.inputs.find(clip);
      if (input == node.inputs.end())
        fail(node, time, "is identity names clip '" + clip + "', which is not connected");
      // Passed through in the output's components, as a render of it would be.
      const ImagePtr same =
          evaluate(*input->second, out.get_double(kOfxPropTime, 0, time), factor, job);
      ImagePtr output = to_rgba(map_components(same, output_components));
      release_inputs(node, time, factor, job);
      return output;
    }
  }

  ImagePtr whole = make_image(window, output_components);
  whole->pixel_aspect = node.pixel_aspect;
  whole->render_scale = scale;
  whole->premultiplication = node.premultiplication;
  whole->unique_id = node.graph->name + "@" + std::to_string(time) + "/" + std::to_string(factor);
  call.output_region = rod;
  const std::vector<OfxRectI> windows =
      node.supports_tiles ? tiles_of(window, options_.tile_width, options_.tile_height)
                          : std::vector<OfxRectI>{window};

  {
    std::lock_guard<std::mutex> lock(calls_mutex_);
    calls_.push_back(&call);
  }
  void* previous_call = t_call;
  t_call = &call;
  OfxStatus status = kOfxStatOK;
  std::string why;
  for (const OfxRectI& tile : windows) {
    // A tile renders into an output image of just its window, as tiling hosts hand them;
    // its pixels then go into the frame's.
    if (windows.size() == 1) {
      call.output = whole;
    } else {
      call.output = make_image(tile, output_components);
      call.output->pixel_aspect = whole->pixel_aspect;
      call.output->render_scale = whole->render_scale;
      call.output->premultiplication = whole->premultiplication;
      call.output->unique_id = whole->unique_id;
    }
    PropertySet in;
    in.set_double(kOfxPropTime, {time});
    in.set_string(kOfxImageEffectPropFieldToRender, {kOfxImageFieldNone});
    in.set_int(kOfxImageEffectPropRenderWindow, {tile.x1, tile.y1, tile.x2, tile.y2});
    in.set_double(kOfxImageEffectPropRenderScale, {scale, scale});
    in.set_int(kOfxImageEffectPropSequentialRenderStatus, {sequential_ || options_.threads == 1});
    in.set_int(kOfxImageEffectPropInteractiveRenderStatus, {0});
    {
      // Thread safety as declared: unsafe plug-ins render one frame at a time across all their
      // instances, instance-safe ones one per instance, fully safe ones freely.
      std::unique_lock<std::mutex> plugin_lock(node.plugin->unsafe_render_mutex, std::defer_lock);
      std::unique_lock<std::mutex> instance_lock(instance.render_mutex, std::defer_lock);
      if (node.thread_safety == kOfxImageEffectRenderUnsafe) plugin_lock.lock();
      else if (node.thread_safety != kOfxImageEffectRenderFullySafe) instance_lock.lock();
      ActionScope scope(&instance, kOfxImageEffectActionRender, time);
      status = node.plugin->call(kOfxImageEffectActionRender, instance.handle(), in.handle(), nullptr);
      if (status != kOfxStatOK) why = failure_text(&instance, scope.context(), status);
    }
    if (status != kOfxStatOK) break;
    if (call.output != whole)
      for (int y = tile.y1; y < tile.y2; ++y)
        std::copy_n(call.output->pixel(tile.x1, y), output_components * (tile.x2 - tile.x1),
                    whole->pixel(tile.x1, y));
  }
  t_call = previous_call;
  {
    std::lock_guard<std::mutex> lock(calls_mutex_);
    calls_.erase(std::find(calls_.begin(), calls_.end(), &call));
  }
  if (status != kOfxStatOK) fail(node, time, "render failed: " + why);
  release_inputs(node, time, factor, job);
  return to_rgba(whole);
}

OfxStatus Renderer::get_image(Effect& instance, const std::string& clip, double time,
                              OfxPropertySetHandle* image) {
  RenderCall* on_demand = nullptr;  // a frame the render's own thread asks without declaring it
  {
    RenderCall* call = static_cast<RenderCall*>(t_call);
    std::lock_guard<std::mutex> lock(calls_mutex_);
    // Threads the plug-in spawned have no current call: find the instance's call that holds
    // this image (concurrent calls of one instance hold the same pixels for a given time).
    if (!call || call->instance != &instance) {
      call = nullptr;
      for (RenderCall* c : calls_) {
        if (c->instance != &instance) continue;
        if (clip == kOfxImageEffectOutputClipName ? c->time == time : c->inputs.count({clip, time})) {
          call = c;
          break;
        }
      }
    }
    if (call) {
      if (clip == kOfxImageEffectOutputClipName) {
        if (call->time != time) return kOfxStatFailed;
        *image = register_image(call->output, call->output_region);
        return kOfxStatOK;
      }
      auto it = call->inputs.find({clip, time});
      if (it != call->inputs.end()) {
        if (!it->second.first) return kOfxStatFailed;
        *image = register_image(it->second.first, it->second.second);
        return kOfxStatOK;
      }
      // A temporal plug-in may fetch a clip at frames it did not declare (openfx-misc's
      // FrameBlend declares Source's range and fetches its FgM clip over it): rendered on
      // demand, on the render's own thread, as interactive hosts do.
      if (call != t_call || !node_of(instance).temporal || !node_of(instance).inputs.count(clip))
        return kOfxStatFailed;
      on_demand = call;
    }
  }
  if (on_demand) {
    RenderNode& node = node_of(instance);
    RenderNode& input = *node.inputs.at(clip);
    try {
      Job& job = *static_cast<Job*>(t_job);
      ImagePtr pixels = map_components(evaluate(input, time, on_demand->factor, job),
                                       node.clip_components.at(clip));
      if (!pixels) return kOfxStatFailed;
      *image = register_image(pixels, region(input, time, on_demand->factor, job));
      return kOfxStatOK;
    } catch (const std::exception& e) {
      if (ActionContext* context = current_action())
        context->messages.emplace_back(kOfxMessageError, e.what());
      return kOfxStatFailed;
    }
  }
  // A user-edited instance change (a pressed button) may fetch inputs: rendered on demand,
  // without the lock (rendering them takes it).
  if (pressing_ != &instance || clip == kOfxImageEffectOutputClipName) return kOfxStatFailed;
  RenderNode& node = node_of(instance);
  auto input = node.inputs.find(clip);
  if (input == node.inputs.end()) return kOfxStatFailed;
  Job job;  // one per fetch: an analysis over a long clip must not hold all its frames
  try {
    ImagePtr pixels = map_components(evaluate(*input->second, time, options_.proxy_factor, job),
                                     node.clip_components.at(clip));
    if (!pixels) return kOfxStatFailed;
    *image = register_image(pixels, region(*input->second, time, options_.proxy_factor, job));
  } catch (const std::exception& e) {
    if (ActionContext* context = current_action()) context->messages.emplace_back(kOfxMessageError, e.what());
    return kOfxStatFailed;
  }
  return kOfxStatOK;
}

OfxStatus Renderer::region_of_definition(Effect& instance, const std::string& clip, double time,
                                         OfxRectD* rod) {
  RenderNode& node = node_of(instance);
  Job scratch;
  Job& job = t_job ? *static_cast<Job*>(t_job) : scratch;
  // A plug-in without multi-resolution support renders (and has its regions) at scale 1.
  const int factor = node.multi_resolution ? options_.proxy_factor : 1;
  if (clip == kOfxImageEffectOutputClipName) {
    auto it = job.regions.find(std::make_tuple(&node, time, factor));
    if (it == job.regions.end()) return kOfxStatFailed;  // asked while computing it
    *rod = it->second;
    return kOfxStatOK;
  }
  auto input = node.inputs.find(clip);
  if (input == node.inputs.end()) {
    *rod = {0, 0, 0, 0};
    return instance.find_clip(clip) ? kOfxStatOK : kOfxStatErrBadHandle;
  }
  try {
    *rod = region(*input->second, time, factor, job);
    if (options_.rod_in_pixels) {
      const double scale = 1.0 / factor, par = input->second->pixel_aspect;
      *rod = {rod->x1 * scale / par, rod->y1 * scale, rod->x2 * scale / par, rod->y2 * scale};
    }
  } catch (const std::exception& e) {
    if (ActionContext* context = current_action()) context->messages.emplace_back(kOfxMessageError, e.what());
    return kOfxStatFailed;
  }
  return kOfxStatOK;
}

}  // namespace mien::render
