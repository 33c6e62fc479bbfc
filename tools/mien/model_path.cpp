#include "model_path.hpp"

#include "mien/base/cache_paths.hpp"

namespace mien::cli {

std::string resolve_model_path(const std::string& name) { return mien::resolve_model_path(name); }

}  // namespace mien::cli
