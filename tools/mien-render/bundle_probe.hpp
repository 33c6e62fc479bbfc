// What one plug-in binary holds, read in a child process, as hosts' plug-in scanners do: a
// binary that crashes, hangs or claims an absurd number of plug-ins while it is opened and
// listed kills only the child, and is skipped with the reason. The host then opens a binary
// itself only when a graph names one of its plug-ins, or --list asks.
#pragma once

#include <string>
#include <vector>

#include "ofxCore.h"

namespace mien::render {

// The most plug-ins one binary may list (openfx-misc's largest lists about 100).
constexpr int kMaxPluginsPerBinary = 4096;

struct ProbedPlugin {
  std::string identifier;
  unsigned major = 0;
  unsigned minor = 0;
};

struct BinaryProbe {
  bool usable = false;  // opened, listed, and not declined by OfxSetHost
  std::vector<ProbedPlugin> plugins;
  std::vector<std::string> problems;  // each "BINARY: what", as --list prints them
};

// A binary's OFX entry points (OfxSetHost is optional; the others are nullptr when absent).
struct EntryPoints {
  int (*count)() = nullptr;
  OfxPlugin* (*get)(int) = nullptr;
  OfxStatus (*set_host)(const OfxHost*) = nullptr;
};
EntryPoints entry_points(void* library);

// Whether the host takes a binary's count of plug-ins, and one of its plug-ins (an image
// effect of API version 1 with an identifier): the child's listing and the host's opening
// apply the same rule.
bool plugin_count_taken(int count);
bool plugin_taken(const OfxPlugin* plugin);

// One probe per binary, in its order. Call before the process starts threads of its own (it
// forks). `host` is handed to each binary's OfxSetHost, as the host proper will.
std::vector<BinaryProbe> probe_binaries(const std::vector<std::string>& binaries,
                                        const OfxHost* host);

}  // namespace mien::render
