// An OpenCue job specification: the XML ("cjsl", DTD version 1.15) that cuebot reads when a
// job is submitted (`cuesubmit`, pycue's `opencue.api.launchSpec`). One job per file, its
// layers in dispatch order and the layer-on-layer dependencies between them.
//
// Plain strings in, XML text out: no core types, so the writer can be checked on its own.
#pragma once

#include <string>
#include <vector>

namespace mien::cli::opencue {

// The DTD version named in the DOCTYPE: PyOutline's default, resolved by cuebot from its
// own copy (cuebot/src/main/resources/public/dtd/cjsl-1.15.dtd).
inline constexpr const char* kSpecVersion = "1.15";

struct Layer {
  std::string name;             // at least 3 of [A-Za-z0-9_.] (cuebot's layer names)
  std::string type = "Render";  // Render, Util or Post
  std::string command;          // one shell line; cuebot fills in #FRAME_START# and the like
  std::string range;            // OpenCue frame set, e.g. "1-100" or "7"
  int chunk = 1;                // frames per task: one task per `chunk` frames of `range`
};

// LAYER_ON_LAYER within the job: no task of `layer` starts before every task of `on_layer`
// has succeeded.
struct LayerDependency {
  std::string layer;
  std::string on_layer;
};

struct EnvironmentVariable {
  std::string name;  // [A-Za-z_][A-Za-z0-9_]*
  std::string value;
};

struct Job {
  std::string show;  // the show must exist on the cuebot
  std::string shot;
  std::string user;  // cuebot refuses "root"
  std::string name;  // cuebot prefixes it with show-shot-user_
  std::vector<EnvironmentVariable> environment;  // set for every task of the job
  std::vector<Layer> layers;
  std::vector<LayerDependency> depends;
};

// The job as a complete XML document. Throws std::invalid_argument naming the field when a
// name breaks cuebot's naming rules, a dependency names a layer the job lacks, or a text
// holds a character XML 1.0 cannot carry (control characters other than tab and newline).
std::string write_spec(const Job& job);

}  // namespace mien::cli::opencue
