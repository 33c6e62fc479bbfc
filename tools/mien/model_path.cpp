#include "model_path.hpp"

#include <cstdlib>
#include <filesystem>

namespace mien::cli {

std::string resolve_model_path(const std::string& name) {
  if (name != "default" && name != "additive") return name;
  const char* cache = std::getenv("MIEN_CACHE");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path root = cache && *cache ? std::filesystem::path(cache)
                                     : xdg && *xdg
                                         ? std::filesystem::path(xdg) / "mien"
                                         : std::filesystem::path(home ? home : ".") / ".cache/mien";
  return (root / "models" / (name + ".mienmodel")).string();
}

}  // namespace mien::cli
