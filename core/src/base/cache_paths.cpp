#include "mien/base/cache_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace mien {

std::string cache_folder() {
  const char* cache = std::getenv("MIEN_CACHE");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (cache && *cache) return cache;
  if (xdg && *xdg) return (std::filesystem::path(xdg) / "mien").string();
  return (std::filesystem::path(home && *home ? home : ".") / ".cache/mien").string();
}

std::string resolve_model_path(const std::string& name) {
  if (name != "default" && name != "additive") return name;
  return (std::filesystem::path(cache_folder()) / "models" / (name + ".mienmodel")).string();
}

}  // namespace mien
