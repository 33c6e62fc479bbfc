#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "action_context.hpp"
#include "mien/base/error.hpp"
#include "param_values.hpp"
#include "render_node.hpp"

namespace mien::render {

std::string RenderNode::label() const {
  std::string text = "node '" + graph->name + "'";
  if (plugin)
    text += " (" + plugin->identifier() + " " + std::to_string(plugin->major()) + "." +
            std::to_string(plugin->minor()) + ")";
  return text;
}

namespace {

[[noreturn]] void fail(const RenderNode& node, const std::string& what) {
  throw Error({}, node.label() + ": " + what);
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

std::string choose_context(RenderNode& node) {
  const auto& contexts = node.plugin->contexts();
  const std::string wanted = node.graph->context;
  if (!wanted.empty()) {
    const std::string name = wanted == "filter" ? kOfxImageEffectContextFilter
                                                : kOfxImageEffectContextGeneral;
    if (!contexts.count(name)) fail(node, "the plug-in has no " + wanted + " context");
    return name;
  }
  bool only_source = true;
  for (const auto& [clip, source] : node.graph->inputs) only_source &= clip == "Source";
  if (only_source && contexts.count(kOfxImageEffectContextFilter))
    return kOfxImageEffectContextFilter;
  if (contexts.count(kOfxImageEffectContextGeneral)) return kOfxImageEffectContextGeneral;
  if (contexts.count(kOfxImageEffectContextFilter)) return kOfxImageEffectContextFilter;
  fail(node, "the plug-in supports neither the filter nor the general context");
}

// The output premultiplication when the plug-in does not choose: premultiplied if any input
// is, else unpremultiplied if any is, else opaque (the specification's rule).
std::string default_premultiplication(const RenderNode& node) {
  std::string result = kOfxImageOpaque;
  for (const auto& [clip, input] : node.inputs) {
    if (input->premultiplication == kOfxImagePreMultiplied) return kOfxImagePreMultiplied;
    if (input->premultiplication == kOfxImageUnPreMultiplied) result = kOfxImageUnPreMultiplied;
  }
  return result;
}

void set_clip_state(Clip& clip, const RenderNode* input, double frame_rate, const OfxRangeD& range,
                    double project_aspect) {
  PropertySet& p = clip.props();
  const bool connected = input != nullptr || clip.is_output();
  p.set_int(kOfxImageClipPropConnected, {connected ? 1 : 0});
  const char* depth = connected ? kOfxBitDepthFloat : kOfxBitDepthNone;
  const char* components = connected ? kOfxImageComponentRGBA : kOfxImageComponentNone;
  p.set_string(kOfxImageEffectPropPixelDepth, {depth});
  p.set_string(kOfxImageClipPropUnmappedPixelDepth, {depth});
  p.set_string(kOfxImageEffectPropComponents, {components});
  p.set_string(kOfxImageClipPropUnmappedComponents, {components});
  p.set_string(kOfxImageEffectPropPreMultiplication,
               {input ? input->premultiplication : std::string(kOfxImageOpaque)});
  p.set_double(kOfxImagePropPixelAspectRatio, {input ? input->pixel_aspect : project_aspect});
  p.set_double(kOfxImageEffectPropFrameRate, {frame_rate});
  p.set_double(kOfxImageEffectPropUnmappedFrameRate, {frame_rate});
  const OfxRangeD r = input ? input->frame_range : range;
  p.set_double(kOfxImageEffectPropFrameRange, {r.min, r.max});
  p.set_double(kOfxImageEffectPropUnmappedFrameRange, {r.min, r.max});
  p.set_string(kOfxImageClipPropFieldOrder, {kOfxImageFieldNone});
  p.set_int(kOfxImageClipPropContinuousSamples, {0});
}

void run_action(RenderNode& node, const char* action, PropertySet* in, PropertySet* out,
                bool must_trap = false) {
  ActionScope scope(node.instance.get(), action, std::nullopt);
  const OfxStatus status = node.plugin->call(action, node.instance->handle(),
                                             in ? in->handle() : nullptr,
                                             out ? out->handle() : nullptr);
  if (status == kOfxStatOK || (!must_trap && status == kOfxStatReplyDefault)) return;
  fail(node, std::string(action) + " failed: " +
                 failure_text(node.instance.get(), scope.context(), status));
}

}  // namespace

void setup_read(RenderNode& node, const std::string& graph_file) {
  try {
    node.sequence = std::make_unique<FrameSequence>(node.graph->path);
  } catch (const Error& e) {
    throw Error({graph_file, std::nullopt, "node '" + node.graph->name + "'.read"}, e.message());
  }
  const auto frames = node.sequence->discover();
  if (frames.empty())
    throw Error({node.graph->path, std::nullopt, ""},
                "node '" + node.graph->name + "': no frame of this sequence on disk");
  node.file_frames.insert(frames.begin(), frames.end());
  const ImageHeader header = read_image_header(node.sequence->path(frames.front()));
  node.pixel_aspect = header.pixel_aspect;
  const bool alpha = std::find(header.channels.begin(), header.channels.end(), "A") !=
                     header.channels.end();
  node.premultiplication = alpha ? kOfxImagePreMultiplied : kOfxImageOpaque;
  node.frame_range = {static_cast<double>(frames.front()), static_cast<double>(frames.back())};
}

void setup_write(RenderNode& node) {
  node.sequence = std::make_unique<FrameSequence>(node.graph->path);
  // A farm job writes into a fresh folder more often than not.
  const std::filesystem::path folder = std::filesystem::path(node.graph->path).parent_path();
  std::error_code error;
  if (!folder.empty()) std::filesystem::create_directories(folder, error);
  if (error)
    throw Error({node.graph->path, std::nullopt, ""},
                "node '" + node.graph->name + "': cannot create the folder: " + error.message());
}

void setup_effect(RenderNode& node, PluginCache& plugins, const ProjectFormat& project,
                  const Graph& graph, ClipSource* source) {
  const GraphNode& g = *node.graph;
  node.plugin = plugins.find(g.plugin, g.major_version);
  if (!node.plugin) {
    std::string version = g.major_version ? " version " + std::to_string(*g.major_version) : "";
    fail(node, "no plug-in '" + g.plugin + "'" + version +
                   " on the plug-in path (OFX_PLUGIN_PATH and --plugin-path)");
  }
  node.plugin->ensure_described();
  node.context = choose_context(node);
  Effect& descriptor = *node.plugin->contexts().at(node.context);
  const PropertySet& dp = descriptor.props();
  if (!contains(dp.get_strings(kOfxImageEffectPropSupportedPixelDepths), kOfxBitDepthFloat))
    fail(node, "the plug-in does not take float images, the only depth this host renders");
  node.multi_resolution = dp.get_int(kOfxImageEffectPropSupportsMultiResolution, 0, 1) != 0;
  node.supports_tiles = dp.get_int(kOfxImageEffectPropSupportsTiles, 0, 1) != 0;
  node.temporal = dp.get_int(kOfxImageEffectPropTemporalClipAccess, 0, 0) != 0;
  node.thread_safety = dp.get_string(kOfxImageEffectPluginRenderThreadSafety, 0,
                                     kOfxImageEffectRenderInstanceSafe);
  node.sequential = dp.get_int(kOfxImageEffectInstancePropSequentialRender, 0, 0);
  node.frame_range = {static_cast<double>(graph.frames.front()),
                      static_cast<double>(graph.frames.back())};

  auto instance = std::make_unique<Effect>(Effect::Kind::instance, node.plugin);
  instance->node_name = g.name;
  instance->source = source;
  PropertySet& p = instance->props();
  p = dp;
  const double width = project.display.width * project.pixel_aspect;
  const double height = project.display.height;
  p.set_string(kOfxPropType, {kOfxTypeImageEffectInstance});
  p.set_string(kOfxImageEffectPropContext, {node.context});
  p.set_pointer(kOfxPropInstanceData, {nullptr});
  p.set_pointer(kOfxImageEffectPropPluginHandle, {node.plugin->descriptor().handle()});
  p.set_int(kOfxPropIsInteractive, {0});
  p.set_double(kOfxImageEffectPropProjectSize, {width, height});
  p.set_double(kOfxImageEffectPropProjectExtent, {width, height});
  p.set_double(kOfxImageEffectPropProjectOffset, {0.0, 0.0});
  p.set_double(kOfxImageEffectPropProjectPixelAspectRatio, {project.pixel_aspect});
  p.set_double(kOfxImageEffectInstancePropEffectDuration,
               {node.frame_range.max - node.frame_range.min + 1});
  p.set_double(kOfxImageEffectPropFrameRate, {graph.frame_rate});

  std::vector<std::string> clip_names;
  for (const auto& clip : descriptor.clips()) {
    Clip* copy = instance->add_clip(clip->name());
    copy->props() = clip->props();
    if (!clip->is_output()) clip_names.push_back(clip->name());
  }
  if (!instance->find_clip(kOfxImageEffectOutputClipName))
    fail(node, "the plug-in defines no Output clip");
  for (const auto& [clip_name, source_name] : g.inputs) {
    Clip* clip = instance->find_clip(clip_name);
    if (!clip || clip->is_output())
      fail(node, "no input clip '" + clip_name + "' (its clips: " + join(clip_names) + ")");
  }
  for (const auto& clip : instance->clips()) {
    if (clip->is_output()) continue;
    const bool optional = clip->props().get_int(kOfxImageClipPropOptional, 0, 0) != 0;
    if (!node.inputs.count(clip->name()) && !optional)
      fail(node, "its clip '" + clip->name() + "' is not optional and not connected");
    if (!contains(clip->props().get_strings(kOfxImageEffectPropSupportedComponents),
                  kOfxImageComponentRGBA))
      fail(node, "clip '" + clip->name() + "' does not take RGBA, the only components this host renders");
  }
  for (const auto& clip : instance->clips()) {
    auto it = node.inputs.find(clip->name());
    set_clip_state(*clip, it == node.inputs.end() ? nullptr : it->second, graph.frame_rate,
                   node.frame_range, project.pixel_aspect);
  }
  for (const auto& param : descriptor.params().params()) {
    Param* copy = instance->params().add(param->type(), param->name());
    copy->props() = param->props();
    copy->reset_to_default();
  }
  node.instance = std::move(instance);
  apply_params(*node.instance, g.params, node.label());

  run_action(node, kOfxActionCreateInstance, nullptr, nullptr);

  // Clip preferences: this host maps nothing, so a plug-in may only confirm RGBA float; it
  // does choose the output's premultiplication.
  PropertySet out;
  const std::string premultiplied = default_premultiplication(node);
  for (const auto& clip : node.instance->clips()) {
    if (!clip->is_output() && !node.inputs.count(clip->name())) continue;
    out.set_string("OfxImageClipPropComponents_" + clip->name(), {kOfxImageComponentRGBA});
    out.set_string("OfxImageClipPropDepth_" + clip->name(), {kOfxBitDepthFloat});
    out.set_double("OfxImageClipPropPAR_" + clip->name(),
                   {clip->props().get_double(kOfxImagePropPixelAspectRatio, 0, 1.0)});
  }
  out.set_double(kOfxImageEffectPropFrameRate, {graph.frame_rate});
  out.set_string(kOfxImageClipPropFieldOrder, {kOfxImageFieldNone});
  out.set_string(kOfxImageEffectPropPreMultiplication, {premultiplied});
  out.set_int(kOfxImageClipPropContinuousSamples, {0});
  out.set_int(kOfxImageEffectFrameVarying, {0});
  run_action(node, kOfxImageEffectActionGetClipPreferences, nullptr, &out);
  for (const auto& clip : node.instance->clips()) {
    if (!clip->is_output() && !node.inputs.count(clip->name())) continue;
    if (out.get_string("OfxImageClipPropComponents_" + clip->name(), 0, kOfxImageComponentRGBA) !=
            kOfxImageComponentRGBA ||
        out.get_string("OfxImageClipPropDepth_" + clip->name(), 0, kOfxBitDepthFloat) !=
            kOfxBitDepthFloat)
      fail(node, "asks for clip '" + clip->name() +
                     "' in other components or depth than RGBA float, which this host cannot map");
  }
  node.premultiplication = out.get_string(kOfxImageEffectPropPreMultiplication, 0, premultiplied);
  node.pixel_aspect = project.pixel_aspect;
  if (!node.inputs.empty()) node.pixel_aspect = node.inputs.begin()->second->pixel_aspect;
  Clip* output = node.instance->find_clip(kOfxImageEffectOutputClipName);
  output->props().set_string(kOfxImageEffectPropPreMultiplication, {node.premultiplication});
  output->props().set_double(kOfxImagePropPixelAspectRatio, {node.pixel_aspect});
}

}  // namespace mien::render
