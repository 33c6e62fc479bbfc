#include "mien/ofx/output_file.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mien/base/error.hpp"
#include "mien/base/utf8.hpp"

namespace mien::ofx {
namespace {

// The top-level "schema" of a JSON file, or "" when the file is no JSON object. Parsed from
// the stream, so a large file that is not JSON (a plate frame) stops at its first byte.
std::string schema_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return "";
  const auto schema = document.find("schema");
  return schema != document.end() && schema->is_string() ? schema->get<std::string>() : "";
}

}  // namespace

void check_output_param(const std::vector<FileParam>& inputs, const FileParam& output,
                        const std::string& schema) {
  // The sidecar records its inputs' names and is JSON, which holds UTF-8 only: refused before
  // the analysis runs, not after (mien/base/utf8.hpp).
  for (const FileParam& file : inputs)
    if (!is_utf8(file.path))
      throw Error({{}, {}, file.param}, "the file name '" + escape_non_utf8(file.path) +
                                            "' is not UTF-8 text, which the sidecar (JSON) must "
                                            "record; rename the file");
  if (!is_utf8(output.path))
    throw Error({{}, {}, output.param}, "the file name '" + escape_non_utf8(output.path) +
                                            "' is not UTF-8 text, which a sidecar (JSON) must be "
                                            "named in; rename the file");
  // The same file, by device and inode after links: only a file that exists can be an input.
  struct stat output_file {};
  if (::stat(output.path.c_str(), &output_file) == 0)
    for (const FileParam& input : inputs) {
      struct stat input_file {};
      if (input.path.empty() || ::stat(input.path.c_str(), &input_file) != 0) continue;
      if (input_file.st_dev == output_file.st_dev && input_file.st_ino == output_file.st_ino)
        throw Error({output.path, {}, output.param},
                    "is the same file as the " + std::string(input.param) + " parameter's (" +
                        input.path +
                        "): refusing to overwrite an input of this node; choose another file");
    }
  std::error_code error;
  if (!std::filesystem::exists(output.path, error)) return;
  if (std::filesystem::is_directory(output.path, error))
    throw Error({output.path, {}, output.param}, "is a folder: choose a file");
  if (std::filesystem::file_size(output.path, error) == 0 && !error)
    return;  // holds nothing to lose
  const std::string found = schema_of(output.path);
  if (found != schema)
    throw Error({output.path, {}, output.param},
                "exists and is not a " + schema + " file (" +
                    (found.empty() ? std::string("not a JSON sidecar") : "its schema is " + found) +
                    "): refusing to replace it; choose another file or remove it");
}

}  // namespace mien::ofx
