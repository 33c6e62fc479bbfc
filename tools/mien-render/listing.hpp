// `mien-render --list`: every plug-in on the path with its version, contexts, clips and
// parameters, as a pipeline TD checks what a farm node can render.
#pragma once

#include <ostream>

#include "plugin_cache.hpp"

namespace mien::render {

// Describes every plug-in (load, describe, describe in context). Returns false when one
// could not be described (it is listed with the reason).
bool list_plugins(PluginCache& plugins, std::ostream& out);

}  // namespace mien::render
