#include "arguments.hpp"

#include <cstdlib>

#include "mien/error.hpp"

namespace mien::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
                     const std::set<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      const std::string name = arg.substr(2);
      if (flags.count(name)) {
        values_.emplace(name, "");
      } else if (options.count(name)) {
        if (i + 1 >= args.size()) throw Error({{}, {}, arg}, "needs a value");
        values_.emplace(name, args[++i]);
      } else {
        throw Error({{}, {}, arg}, "unknown option");
      }
    } else if (arg == "-o" && options.count("out")) {
      if (i + 1 >= args.size()) throw Error({{}, {}, "-o"}, "needs a value");
      values_.emplace("out", args[++i]);
    } else {
      positional_.push_back(arg);
    }
  }
}

std::string Arguments::get(const std::string& name, const std::string& fallback) const {
  const auto found = values_.find(name);
  return found == values_.end() ? fallback : found->second;
}

std::string Arguments::require(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) throw Error({{}, {}, "--" + name}, "is required");
  return found->second;
}

int Arguments::get_int(const std::string& name, int fallback) const {
  if (!has(name)) return fallback;
  const std::string text = get(name, "");
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
    throw Error({{}, {}, "--" + name}, "'" + text + "' is not an integer");
  return static_cast<int>(value);
}

double Arguments::get_double(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string text = get(name, "");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw Error({{}, {}, "--" + name}, "'" + text + "' is not a number");
  return value;
}

std::vector<std::string> Arguments::all(const std::string& name) const {
  std::vector<std::string> list;
  const auto range = values_.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) list.push_back(it->second);
  return list;
}

}  // namespace mien::cli
