// Where Mien's prepared data lives: $MIEN_CACHE, else $XDG_CACHE_HOME/mien, else
// ~/.cache/mien (the folder scripts/fetch-data.sh and scripts/build-model.sh fill). One
// rule for the command line and the OFX nodes.
#pragma once

#include <string>

namespace mien {

std::string cache_folder();

// A model named "default" or "additive" is the model scripts/build-model.sh built in the
// cache; any other name is a path, returned as it is.
std::string resolve_model_path(const std::string& name);

}  // namespace mien
