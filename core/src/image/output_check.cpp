#include "mien/image/output_check.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <utility>

#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

using Identity = std::pair<dev_t, ino_t>;

// Device and inode of the file `path` names after following links; false when missing.
bool identity_of(const std::string& path, Identity& identity) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  identity = {info.st_dev, info.st_ino};
  return true;
}

}  // namespace

std::vector<std::string> sequence_paths(const FrameSequence& sequence,
                                        const std::vector<int>& frames) {
  std::vector<std::string> paths;
  paths.reserve(frames.size());
  for (int frame : frames) paths.push_back(sequence.path(frame));
  return paths;
}

void check_outputs(const std::vector<std::string>& inputs,
                   const std::vector<std::string>& outputs) {
  std::map<Identity, const std::string*> read;
  for (const std::string& input : inputs) {
    Identity identity;
    if (identity_of(input, identity)) read.emplace(identity, &input);
  }
  std::map<Identity, const std::string*> written;
  std::map<std::string, const std::string*> written_new;  // outputs that do not exist yet
  for (const std::string& output : outputs) {
    const std::string resolved = resolve_output_path(output);
    Identity identity;
    if (identity_of(resolved, identity)) {
      const auto input = read.find(identity);
      if (input != read.end())
        throw Error({output, {}, {}},
                    input->second->compare(output) == 0
                        ? "is also an input of this command: refusing to overwrite it"
                        : "is the same file as the input '" + *input->second +
                              "': refusing to overwrite an input");
      const auto [other, fresh] = written.emplace(identity, &output);
      if (!fresh)
        throw Error({output, {}, {}}, "is the same file as the output '" + *other->second +
                                          "': give two outputs two names");
    } else {
      const std::string key = std::filesystem::absolute(resolved).lexically_normal().string();
      const auto [other, fresh] = written_new.emplace(key, &output);
      if (!fresh)
        throw Error({output, {}, {}}, "is the same file as the output '" + *other->second +
                                          "': give two outputs two names");
    }
  }
}

}  // namespace mien
