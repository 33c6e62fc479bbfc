// A plug-in made with this layer: its declarative definition (identifier, version,
// contexts, thread safety, render scale and tiling support, then describe-in-context and
// a factory), and the instance class it derives from Effect, which fetches its clips and
// parameters once in its constructor and overrides the actions it answers.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mien/ofx/property_set.hpp"
#include "ofxImageEffect.h"

namespace mien::ofx {

struct RenderArguments {
  double time = 0;
  OfxRectI window{0, 0, 0, 0};        // pixel coordinates to fill
  OfxPointD render_scale{1.0, 1.0};
  std::string field = kOfxImageFieldNone;
  bool sequential = false;
  bool interactive = false;
};

struct Identity {
  std::string clip;  // the clip to pass through
  double time = 0;   // at this time
};

// Frames the effect needs from each input clip to render one frame (temporal effects).
class FramesNeeded {
 public:
  explicit FramesNeeded(PropertySet out) : out_(out) {}
  // Adds the range [first, last] of `clip`; call several times for disjoint ranges.
  void add(const std::string& clip, double first, double last);
  bool any() const { return any_; }

 private:
  PropertySet out_;
  std::vector<std::pair<std::string, std::vector<double>>> ranges_;
  bool any_ = false;
};

// The region of each input clip an effect needs to render a window (canonical coordinates).
class RegionsOfInterest {
 public:
  explicit RegionsOfInterest(PropertySet out) : out_(out) {}
  void set(const std::string& clip, const OfxRectD& region);
  bool any() const { return any_; }

 private:
  PropertySet out_;
  bool any_ = false;
};

class Effect {
 public:
  explicit Effect(OfxImageEffectHandle handle) : handle_(handle) {}
  virtual ~Effect() = default;
  Effect(const Effect&) = delete;
  Effect& operator=(const Effect&) = delete;

  OfxImageEffectHandle handle() const { return handle_; }
  // The context the host made this instance in (kOfxImageEffectContextFilter, ...General).
  std::string context() const;

  virtual void render(const RenderArguments& args) = 0;
  // Nothing: the host uses its default.
  virtual std::optional<Identity> is_identity(const RenderArguments&) { return std::nullopt; }
  virtual std::optional<OfxRectD> region_of_definition(double /*time*/, OfxPointD /*scale*/) {
    return std::nullopt;
  }
  virtual void frames_needed(double /*time*/, FramesNeeded& /*needed*/) {}
  // `window`: the output region being rendered, canonical coordinates. Nothing set: the
  // host's default (each input's region of interest is the window).
  virtual void regions_of_interest(double /*time*/, const OfxRectD& /*window*/, RegionsOfInterest& /*rois*/) {}
  virtual void changed_param(const std::string& /*name*/, const std::string& /*reason*/,
                             double /*time*/) {}
  virtual void begin_sequence(double /*first*/, double /*last*/) {}
  virtual void end_sequence(double /*first*/, double /*last*/) {}

 private:
  OfxImageEffectHandle handle_;
};

struct PluginDefinition {
  const char* identifier = nullptr;  // reverse domain, e.g. "org.mien.FitFace"
  unsigned major_version = 1;
  unsigned minor_version = 0;
  const char* label = "";
  const char* grouping = "Mien";
  const char* description = "";
  std::vector<const char*> contexts{kOfxImageEffectContextFilter};
  const char* thread_safety = kOfxImageEffectRenderFullySafe;
  bool supports_tiles = true;
  bool multi_resolution = true;  // false: the host must render it at render scale 1
  bool temporal_access = false;
  // The output changes from frame to frame even where the inputs do not (a retime): the
  // clip-preferences action says so (kOfxImageEffectFrameVarying), so hosts do not cache one
  // frame for all.
  bool frame_varying = false;
  // Clips and parameters of one context.
  std::function<void(OfxImageEffectHandle descriptor, const std::string& context)> describe_in_context;
  std::function<std::unique_ptr<Effect>(OfxImageEffectHandle instance)> create;
};

// Handles one action for `definition`, inside the error boundary.
OfxStatus dispatch(const PluginDefinition& definition, const char* action, const void* handle,
                   OfxPropertySetHandle in, OfxPropertySetHandle out) noexcept;

// The main entry point and OfxPlugin of the plug-in `Definition()` returns.
template <const PluginDefinition& (*Definition)()>
OfxStatus main_entry(const char* action, const void* handle, OfxPropertySetHandle in,
                     OfxPropertySetHandle out) {
  return dispatch(Definition(), action, handle, in, out);
}

void set_host(OfxHost* host);

template <const PluginDefinition& (*Definition)()>
OfxPlugin plugin_struct() {
  const PluginDefinition& d = Definition();
  return OfxPlugin{kOfxImageEffectPluginApi, kOfxImageEffectPluginApiVersion, d.identifier,
                   d.major_version, d.minor_version, set_host, &main_entry<Definition>};
}

// Every bundle defines this, through MIEN_OFX_BUNDLE: the plug-ins it holds
// (src/entry_points.cpp exports them).
const std::vector<OfxPlugin>& bundle_plugins();

// The definition `Make()` returns, built once, on first use.
template <PluginDefinition (*Make)()>
const PluginDefinition& definition_of() {
  static const PluginDefinition definition = Make();
  return definition;
}

// The OfxPlugin of each definition, in order.
template <PluginDefinition (*... Make)()>
const std::vector<OfxPlugin>& plugins_of() {
  static const std::vector<OfxPlugin> plugins = {plugin_struct<&definition_of<Make>>()...};
  return plugins;
}

}  // namespace mien::ofx

// A bundle's registration, one line in one of its files (outside any namespace):
//   MIEN_OFX_BUNDLE(mien::ofx::track_landmarks_definition, mien::ofx::fit_face_definition, ...)
// where each `mien::ofx::PluginDefinition NAME()` describes a node; the bundle holds them in
// that order (plugins/mien_bundle.cpp lists the five nodes, tests/ofx its test plug-ins).
#define MIEN_OFX_BUNDLE(...)                                      \
  const std::vector<OfxPlugin>& mien::ofx::bundle_plugins() {    \
    return mien::ofx::plugins_of<__VA_ARGS__>();                  \
  }

namespace mien::ofx {

}  // namespace mien::ofx
