#include "mien/text_file.hpp"

#include <fstream>
#include <iterator>

#include "mien/error.hpp"

namespace mien {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path, {}, {}}, "cannot open");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw Error({path, {}, {}}, "read failed");
  return text;
}

}  // namespace mien
