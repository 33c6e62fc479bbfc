// The plug-ins on the plug-in path: bundles found and their binaries listed in a child
// process each (bundle_probe.hpp); a binary opened in this process, and each image effect
// loaded and described, on first use (all of them for --list).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bundle_probe.hpp"
#include "host_objects.hpp"
#include "ofxCore.h"

namespace mien::render {

struct PluginBinary {
  std::string bundle_path;
  std::string binary_path;
  std::vector<ProbedPlugin> listed;  // what the child process found in it
  bool opened = false;
  void* library = nullptr;
};

class Plugin {
 public:
  Plugin(PluginBinary* binary, OfxPlugin* ofx);

  const std::string& identifier() const { return identifier_; }
  unsigned major() const { return major_; }
  unsigned minor() const { return minor_; }
  const PluginBinary& binary() const { return *binary_; }

  // Load and describe actions, then describe in context for each context both sides
  // support. Throws mien::Error with the plug-in's own message when one fails.
  void ensure_described();
  Effect& descriptor();
  // Contexts described (filter and general, the ones this host supports).
  const std::map<std::string, std::unique_ptr<Effect>>& contexts() const { return contexts_; }
  // Calls the plug-in's entry point; a C++ exception thrown across it is caught here.
  OfxStatus call(const char* action, const void* handle, OfxPropertySetHandle in,
                 OfxPropertySetHandle out);
  // Unload, when loaded.
  void unload();

  // Held around render calls when the plug-in is not thread safe at all.
  std::mutex unsafe_render_mutex;

 private:
  PluginBinary* binary_;
  OfxPlugin* ofx_;
  std::string identifier_;
  unsigned major_ = 0;
  unsigned minor_ = 0;
  bool loaded_ = false;
  bool described_ = false;
  std::unique_ptr<Effect> descriptor_;
  std::map<std::string, std::unique_ptr<Effect>> contexts_;
};

class PluginCache {
 public:
  // Bundles under the folders of $OFX_PLUGIN_PATH (':'-separated) and `extra_paths`, each
  // binary listed in a child process. Call before the process starts threads.
  void scan(const std::vector<std::string>& extra_paths);
  // Highest minor version of `identifier` with the major version asked for (any when
  // absent), its binary opened; nullptr when there is none.
  Plugin* find(const std::string& identifier, std::optional<unsigned> major);
  // Every listed binary opened: all the plug-ins (--list).
  const std::vector<std::unique_ptr<Plugin>>& all_plugins();
  // Binaries that could not be opened or listed, or were not OFX, with the reason.
  const std::vector<std::string>& problems() const { return problems_; }
  void unload_all();

 private:
  void open(PluginBinary& binary);
  std::vector<std::unique_ptr<PluginBinary>> binaries_;
  std::vector<std::unique_ptr<Plugin>> plugins_;
  std::vector<std::string> problems_;
};

}  // namespace mien::render
