#include "plugin_cache.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "action_context.hpp"
#include "host.hpp"
#include "mien/base/error.hpp"
#include "ofxImageEffect.h"

namespace fs = std::filesystem;

namespace mien::render {

namespace {

const char* const kHostContexts[] = {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral};

// What a descriptor holds before the plug-in's describe action: the specification's
// defaults, so that a plug-in that sets nothing still reads the documented values.
void set_descriptor_defaults(PropertySet& p, const Plugin& plugin) {
  p.set_string(kOfxPropType, {kOfxTypeImageEffect});
  p.set_string(kOfxPropLabel, {plugin.identifier()});
  p.set_string(kOfxPropShortLabel, {plugin.identifier()});
  p.set_string(kOfxPropLongLabel, {plugin.identifier()});
  p.set_int(kOfxPropVersion, {static_cast<int>(plugin.major()), static_cast<int>(plugin.minor())});
  p.set_string(kOfxPropVersionLabel, {""});
  p.set_string(kOfxPropPluginDescription, {""});
  p.set_string(kOfxImageEffectPropSupportedContexts, {});
  p.set_string(kOfxImageEffectPluginPropGrouping, {""});
  p.set_int(kOfxImageEffectPluginPropSingleInstance, {0});
  p.set_string(kOfxImageEffectPluginRenderThreadSafety, {kOfxImageEffectRenderInstanceSafe});
  p.set_int(kOfxImageEffectPluginPropHostFrameThreading, {1});
  p.set_int(kOfxImageEffectPropSupportsMultiResolution, {1});
  p.set_int(kOfxImageEffectPropSupportsTiles, {1});
  p.set_int(kOfxImageEffectPropTemporalClipAccess, {0});
  p.set_string(kOfxImageEffectPropSupportedPixelDepths, {});
  p.set_int(kOfxImageEffectPluginPropFieldRenderTwiceAlways, {1});
  p.set_int(kOfxImageEffectPropSupportsMultipleClipDepths, {0});
  p.set_int(kOfxImageEffectPropSupportsMultipleClipPARs, {0});
  p.set_int(kOfxImageEffectInstancePropSequentialRender, {0});
  p.set_string(kOfxImageEffectPropClipPreferencesSlaveParam, {});
  p.set_pointer(kOfxImageEffectPluginPropOverlayInteractV1, {nullptr});
  p.set_string(kOfxPluginPropFilePath, {plugin.binary().bundle_path});
}

bool accepted(OfxStatus status) { return status == kOfxStatOK || status == kOfxStatReplyDefault; }

}  // namespace

Plugin::Plugin(PluginBinary* binary, OfxPlugin* ofx)
    : binary_(binary),
      ofx_(ofx),
      identifier_(ofx->pluginIdentifier ? ofx->pluginIdentifier : ""),
      major_(ofx->pluginVersionMajor),
      minor_(ofx->pluginVersionMinor) {}

OfxStatus Plugin::call(const char* action, const void* handle, OfxPropertySetHandle in,
                       OfxPropertySetHandle out) {
  try {
    return ofx_->mainEntry(action, handle, in, out);
  } catch (...) {
    // Undefined behaviour in the plug-in, but the host need not die of it.
    if (ActionContext* context = current_action())
      context->messages.emplace_back(kOfxMessageError,
                                     "a C++ exception escaped the plug-in's entry point");
    return kOfxStatErrFatal;
  }
}

void Plugin::ensure_described() {
  if (described_) return;
  auto fail = [&](const std::string& what) {
    throw Error({binary_->binary_path, std::nullopt, identifier_}, what);
  };
  if (!ofx_->mainEntry) fail("no main entry point");
  if (ofx_->setHost) ofx_->setHost(ofx_host());
  {
    ActionScope scope(nullptr, kOfxActionLoad, std::nullopt);
    const OfxStatus status = call(kOfxActionLoad, nullptr, nullptr, nullptr);
    if (!accepted(status)) fail("load action failed: " + failure_text(nullptr, scope.context(), status));
  }
  loaded_ = true;
  descriptor_ = std::make_unique<Effect>(Effect::Kind::descriptor, this);
  set_descriptor_defaults(descriptor_->props(), *this);
  {
    ActionScope scope(descriptor_.get(), kOfxActionDescribe, std::nullopt);
    const OfxStatus status = call(kOfxActionDescribe, descriptor_->handle(), nullptr, nullptr);
    if (!accepted(status))
      fail("describe action failed: " + failure_text(descriptor_.get(), scope.context(), status));
  }
  const auto supported = descriptor_->props().get_strings(kOfxImageEffectPropSupportedContexts);
  for (const char* context : kHostContexts) {
    if (std::find(supported.begin(), supported.end(), context) == supported.end()) continue;
    auto effect = std::make_unique<Effect>(Effect::Kind::context_descriptor, this);
    effect->props() = descriptor_->props();
    effect->props().set_string(kOfxImageEffectPropContext, {context});
    PropertySet in;
    in.set_string(kOfxImageEffectPropContext, {context});
    ActionScope scope(effect.get(), kOfxImageEffectActionDescribeInContext, std::nullopt);
    const OfxStatus status =
        call(kOfxImageEffectActionDescribeInContext, effect->handle(), in.handle(), nullptr);
    if (!accepted(status))
      fail(std::string("describe in context ") + context +
           " failed: " + failure_text(effect.get(), scope.context(), status));
    contexts_[context] = std::move(effect);
  }
  described_ = true;
}

Effect& Plugin::descriptor() {
  ensure_described();
  return *descriptor_;
}

void Plugin::unload() {
  if (!loaded_) return;
  ActionScope scope(nullptr, kOfxActionUnload, std::nullopt);
  call(kOfxActionUnload, nullptr, nullptr, nullptr);
  loaded_ = false;
}

void PluginCache::open(PluginBinary& binary) {
  if (binary.opened) return;
  binary.opened = true;
  // RTLD_LOCAL: each bundle keeps its own symbols (two bundles may both link libmien).
  void* library = dlopen(binary.binary_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) {  // it opened in the child a moment ago
    const char* why = dlerror();
    problems_.push_back(binary.binary_path + ": cannot open: " + (why ? why : "unknown reason"));
    return;
  }
  const auto [count, get, set_host] = entry_points(library);
  binary.library = library;
  if (!count || !get) return;
  if (set_host && set_host(ofx_host()) == kOfxStatFailed) return;
  // The child listed these already (bundle_probe.cpp): the same checks, without its messages.
  const int n = count();
  if (!plugin_count_taken(n)) return;
  for (int i = 0; i < n; ++i)
    if (OfxPlugin* plugin = get(i); plugin_taken(plugin))
      plugins_.push_back(std::make_unique<Plugin>(&binary, plugin));
}

void PluginCache::scan(const std::vector<std::string>& extra_paths) {
  std::vector<std::string> folders = extra_paths;
  if (const char* env = std::getenv("OFX_PLUGIN_PATH")) {
    std::stringstream stream(env);
    std::string item;
    while (std::getline(stream, item, ':'))
      if (!item.empty()) folders.push_back(item);
  }
  std::set<std::string> seen;
  std::vector<std::string> found_bundles, found_binaries;
  auto add_bundle = [&](const fs::path& bundle) {
    std::error_code error;
    const std::string canonical = fs::weakly_canonical(bundle, error).string();
    if (!seen.insert(canonical).second) return;
    const std::string name = bundle.filename().string();
    const std::string stem = name.substr(0, name.size() - std::string(".bundle").size());
    const fs::path folder = bundle / "Contents" / "Linux-x86-64";
    fs::path binary = folder / stem;
    if (!fs::exists(binary, error)) {
      // Bundles whose binary is named otherwise: take the folder's .ofx file.
      binary.clear();
      for (const auto& entry : fs::directory_iterator(folder, error))
        if (entry.path().extension() == ".ofx") binary = entry.path();
    }
    if (binary.empty()) {
      problems_.push_back(bundle.string() + ": no Contents/Linux-x86-64/*.ofx binary");
      return;
    }
    found_bundles.push_back(bundle.string());
    found_binaries.push_back(binary.string());
  };
  auto is_bundle = [](const fs::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 11 && name.compare(name.size() - 11, 11, ".ofx.bundle") == 0;
  };
  for (const std::string& folder : folders) {
    std::error_code error;
    if (is_bundle(folder)) {
      add_bundle(folder);
      continue;
    }
    if (!fs::is_directory(folder, error)) continue;
    std::vector<fs::path> bundles;
    for (auto it = fs::recursive_directory_iterator(folder, error);
         it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (error) break;
      if (it->is_directory(error) && is_bundle(it->path())) {
        bundles.push_back(it->path());
        it.disable_recursion_pending();
      }
    }
    std::sort(bundles.begin(), bundles.end());  // a stable order, whatever the file system's
    for (const auto& bundle : bundles) add_bundle(bundle);
  }
  std::vector<BinaryProbe> probes = probe_binaries(found_binaries, ofx_host());
  for (size_t i = 0; i < probes.size(); ++i) {
    problems_.insert(problems_.end(), probes[i].problems.begin(), probes[i].problems.end());
    if (!probes[i].usable) continue;
    auto entry = std::make_unique<PluginBinary>();
    entry->bundle_path = found_bundles[i];
    entry->binary_path = found_binaries[i];
    entry->listed = std::move(probes[i].plugins);
    binaries_.push_back(std::move(entry));
  }
}

Plugin* PluginCache::find(const std::string& identifier, std::optional<unsigned> major) {
  PluginBinary* best_binary = nullptr;
  const ProbedPlugin* best = nullptr;
  for (auto& binary : binaries_)
    for (const ProbedPlugin& plugin : binary->listed) {
      if (plugin.identifier != identifier) continue;
      if (major && plugin.major != *major) continue;
      if (!best || plugin.major > best->major ||
          (plugin.major == best->major && plugin.minor > best->minor)) {
        best = &plugin;
        best_binary = binary.get();
      }
    }
  if (!best) return nullptr;
  open(*best_binary);
  for (auto& plugin : plugins_)
    if (&plugin->binary() == best_binary && plugin->identifier() == identifier &&
        plugin->major() == best->major && plugin->minor() == best->minor)
      return plugin.get();
  return nullptr;  // the binary listed it in the child, but not here
}

const std::vector<std::unique_ptr<Plugin>>& PluginCache::all_plugins() {
  for (auto& binary : binaries_) open(*binary);
  return plugins_;
}

void PluginCache::unload_all() {
  // The binaries stay mapped: unloading code that registered thread-local or static
  // destructors before the process ends would be riskier than keeping it.
  for (auto& plugin : plugins_) plugin->unload();
}

}  // namespace mien::render
