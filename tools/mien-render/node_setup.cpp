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

std::optional<ReadFrame> read_frame_at(const RenderNode& node, double time) {
  const double whole = std::round(time);
  if (whole != time || std::abs(whole) > 1e9) return std::nullopt;
  const int frame = static_cast<int>(whole);
  if (node.file_frames.count(frame)) return ReadFrame{frame, false};
  const int first = *node.file_frames.begin(), last = *node.file_frames.rbegin();
  const std::string on_disk =
      " (on disk: " + std::to_string(first) + "-" + std::to_string(last) + ")";
  const std::string at = node.label() + ": frame " + std::to_string(frame);
  if (frame > first && frame < last)
    throw Error({},
                at + " is missing inside the sequence: " + node.sequence->path(frame) + on_disk);
  const char* side = frame < first ? "before" : "after";
  const std::string& rule = frame < first ? node.graph->before : node.graph->after;
  if (rule == "error")
    throw Error({}, at + " is " + side + " the sequence" + on_disk + " and its \"" + side +
                        "\" rule is \"error\"");
  return ReadFrame{frame < first ? first : last, rule == "black"};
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
  // The filter context unless it has a mandatory clip the graph leaves unconnected (a Mask
  // that only the general context makes optional, as openfx-misc's TransformMasked has).
  auto filter_fits = [&] {
    auto filter = contexts.find(kOfxImageEffectContextFilter);
    if (filter == contexts.end()) return false;
    for (const auto& clip : filter->second->clips())
      if (!clip->is_output() && !node.graph->inputs.count(clip->name()) &&
          !clip->props().get_int(kOfxImageClipPropOptional, 0, 0))
        return false;
    return true;
  };
  if (only_source && filter_fits()) return kOfxImageEffectContextFilter;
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

// `components`: the count the clip is mapped to (0: unconnected). Inputs are RGBA unmapped.
void set_clip_state(Clip& clip, const RenderNode* input, int components, double frame_rate,
                    const OfxRangeD& range, double project_aspect) {
  PropertySet& p = clip.props();
  const bool connected = input != nullptr || clip.is_output();
  p.set_int(kOfxImageClipPropConnected, {connected ? 1 : 0});
  const char* depth = connected ? kOfxBitDepthFloat : kOfxBitDepthNone;
  p.set_string(kOfxImageEffectPropPixelDepth, {depth});
  p.set_string(kOfxImageClipPropUnmappedPixelDepth, {depth});
  p.set_string(kOfxImageEffectPropComponents, {component_name(components)});
  p.set_string(kOfxImageClipPropUnmappedComponents,
               {input ? kOfxImageComponentRGBA : component_name(components)});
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

// A spatial double whose default is stated in normalised coordinates (0.5: the middle of the
// frame, as Transform's centre) gets it in canonical ones: value × project size (this host's
// project offset is 0).
void canonical_default(Param& param, const ProjectFormat& project) {
  PropertySet& p = param.props();
  if (param.is_text() || param.is_integer() ||
      p.get_string(kOfxParamPropDefaultCoordinateSystem, 0, "") != kOfxParamCoordinatesNormalised)
    return;
  const std::string type = p.get_string(kOfxParamPropDoubleType, 0, "");
  const double size[2] = {project.display.width * project.pixel_aspect,
                          static_cast<double>(project.display.height)};
  const bool x = type == kOfxParamDoubleTypeX || type == kOfxParamDoubleTypeXAbsolute;
  const bool y = type == kOfxParamDoubleTypeY || type == kOfxParamDoubleTypeYAbsolute;
  const bool xy = type == kOfxParamDoubleTypeXY || type == kOfxParamDoubleTypeXYAbsolute;
  if (!x && !y && !xy) return;
  std::vector<double> value = p.get_doubles(kOfxParamPropDefault);
  for (size_t i = 0; i < value.size() && i < 2; ++i) value[i] *= size[y ? 1 : (xy ? i : 0)];
  p.set_double(kOfxParamPropDefault, value);
  p.set_string(kOfxParamPropDefaultCoordinateSystem, {kOfxParamCoordinatesCanonical});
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

// Each connected input as a user's connection, as interactive hosts announce it: openfx-misc's
// filters take the Source's premultiplication from it (Invert unpremultiplies then).
void announce_connected_clips(RenderNode& node, double time) {
  for (const auto& [clip, input] : node.inputs) {
    PropertySet bracket, in;
    bracket.set_string(kOfxPropChangeReason, {kOfxChangeUserEdited});
    in.set_string(kOfxPropType, {kOfxTypeClip});
    in.set_string(kOfxPropName, {clip});
    in.set_string(kOfxPropChangeReason, {kOfxChangeUserEdited});
    in.set_double(kOfxPropTime, {time});
    in.set_double(kOfxImageEffectPropRenderScale, {1.0, 1.0});
    run_action(node, kOfxActionBeginInstanceChanged, &bracket, nullptr);
    run_action(node, kOfxActionInstanceChanged, &in, nullptr);
    run_action(node, kOfxActionEndInstanceChanged, &bracket, nullptr);
  }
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
  node.display = header.display_window;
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
    const size_t skipped = plugins.problems().size();
    fail(node, "no plug-in '" + g.plugin + "'" + version +
                   " on the plug-in path (OFX_PLUGIN_PATH and --plugin-path)" +
                   (skipped ? "; " + std::to_string(skipped) +
                                  " binaries or plug-ins there were skipped: --list says why"
                            : ""));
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
  // What each clip gets: an unconnected optional clip nothing (it is not checked: a Mask clip
  // that takes Alpha only is common); a connected one the closest layout it takes.
  for (const auto& clip : instance->clips()) {
    const bool connected = clip->is_output() || node.inputs.count(clip->name());
    const bool optional = clip->props().get_int(kOfxImageClipPropOptional, 0, 0) != 0;
    if (!connected && !optional)
      fail(node, "its clip '" + clip->name() + "' is not optional and not connected");
    if (!connected) continue;
    const auto supported = clip->props().get_strings(kOfxImageEffectPropSupportedComponents);
    // An output that declares nothing is taken to be RGBA, as its inputs are.
    const std::string components = clip->is_output() && supported.empty()
                                       ? kOfxImageComponentRGBA
                                       : closest_components(supported);
    if (components.empty())
      fail(node, "clip '" + clip->name() + "' takes none of RGBA, RGB and Alpha (it takes " +
                     join(supported) + "), the components this host maps");
    node.clip_components[clip->name()] = component_count(components);
  }
  for (const auto& clip : instance->clips()) {
    auto it = node.inputs.find(clip->name());
    auto components = node.clip_components.find(clip->name());
    set_clip_state(*clip, it == node.inputs.end() ? nullptr : it->second,
                   components == node.clip_components.end() ? 0 : components->second,
                   graph.frame_rate, node.frame_range, project.pixel_aspect);
  }
  for (const auto& param : descriptor.params().params()) {
    Param* copy = instance->params().add(param->type(), param->name());
    copy->props() = param->props();
    canonical_default(*copy, project);
    copy->reset_to_default();
  }
  node.instance = std::move(instance);
  apply_params(*node.instance, g.params, node.label());

  run_action(node, kOfxActionCreateInstance, nullptr, nullptr);
  announce_connected_clips(node, graph.frames.front());

  // Clip preferences: a plug-in may map any connected clip to RGBA, RGB or Alpha (the host
  // converts at its boundary), must keep float, and chooses the output's premultiplication.
  PropertySet out;
  const std::string premultiplied = default_premultiplication(node);
  for (const auto& clip : node.instance->clips()) {
    if (!clip->is_output() && !node.inputs.count(clip->name())) continue;
    out.set_string("OfxImageClipPropComponents_" + clip->name(),
                   {component_name(node.clip_components.at(clip->name()))});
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
    const std::string components =
        out.get_string("OfxImageClipPropComponents_" + clip->name(), 0,
                       component_name(node.clip_components.at(clip->name())));
    if (!component_count(components) || out.get_string("OfxImageClipPropDepth_" + clip->name(), 0,
                                                       kOfxBitDepthFloat) != kOfxBitDepthFloat)
      fail(node, "asks for clip '" + clip->name() + "' as " + components + " " +
                     out.get_string("OfxImageClipPropDepth_" + clip->name(), 0, "") +
                     "; this host maps float RGBA, RGB and Alpha only");
    node.clip_components[clip->name()] = component_count(components);
    clip->props().set_string(kOfxImageEffectPropComponents, {components});
  }
  node.premultiplication = out.get_string(kOfxImageEffectPropPreMultiplication, 0, premultiplied);
  node.pixel_aspect = project.pixel_aspect;
  if (!node.inputs.empty()) node.pixel_aspect = node.inputs.begin()->second->pixel_aspect;
  Clip* output = node.instance->find_clip(kOfxImageEffectOutputClipName);
  output->props().set_string(kOfxImageEffectPropPreMultiplication, {node.premultiplication});
  output->props().set_double(kOfxImagePropPixelAspectRatio, {node.pixel_aspect});
}

}  // namespace mien::render
