// Where `--model NAME` points: 'default' and 'additive' are the models scripts/build-model.sh
// built in the cache ($MIEN_CACHE, else $XDG_CACHE_HOME/mien, else ~/.cache/mien); anything
// else is a path.
#pragma once

#include <string>

namespace mien::cli {

std::string resolve_model_path(const std::string& name);

}  // namespace mien::cli
