#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mien/base/error.hpp"
#include "mien/image/frame_rate.hpp"

namespace mien::cli {
namespace {

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
                     const std::set<std::string>& flags, const std::set<std::string>& repeatable) {
  auto add = [&](const std::string& name, const std::string& value, const std::string& spelled) {
    // A second value used to be ignored silently: the run did not do what was typed.
    if (values_.count(name) && !repeatable.count(name))
      throw Error({{}, {}, spelled}, "is given more than once");
    values_.emplace(name, value);
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") throw HelpRequested{};
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      const std::string name = arg.substr(2);
      if (flags.count(name)) {
        add(name, "", arg);
      } else if (options.count(name)) {
        if (i + 1 >= args.size()) throw Error({{}, {}, arg}, "needs a value");
        add(name, args[++i], arg);
      } else {
        throw Error({{}, {}, arg}, "unknown option");
      }
    } else if (arg == "-o" && options.count("out")) {
      if (i + 1 >= args.size()) throw Error({{}, {}, "-o"}, "needs a value");
      add("out", args[++i], "-o/--out");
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

int parse_int(const std::string& text, const std::string& what, int low, int high) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text.find_first_of(" \t") != std::string::npos)
    throw Error({{}, {}, what}, "'" + text + "' is not a whole number");
  if (errno == ERANGE || value < low || value > high)
    throw Error({{}, {}, what}, "'" + text + "' is out of range: must be " + std::to_string(low) +
                                    " to " + std::to_string(high));
  return static_cast<int>(value);
}

double parse_double(const std::string& text, const std::string& what, double low, double high) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || text.find_first_of(" \t") != std::string::npos)
    throw Error({{}, {}, what}, "'" + text + "' is not a number");
  if (!std::isfinite(value)) throw Error({{}, {}, what}, "'" + text + "' is not a finite number");
  if (value < low || value > high)
    throw Error({{}, {}, what}, "'" + text + "' is out of range: must be " + number_text(low) +
                                    " to " + number_text(high));
  return value;
}

int Arguments::get_int(const std::string& name, int fallback, int low, int high) const {
  return has(name) ? parse_int(get(name, ""), "--" + name, low, high) : fallback;
}

double Arguments::get_double(const std::string& name, double fallback, double low,
                             double high) const {
  return has(name) ? parse_double(get(name, ""), "--" + name, low, high) : fallback;
}

std::optional<double> frame_rate_option(const Arguments& a) {
  if (!a.has("fps")) return std::nullopt;
  const double fps = parse_double(a.get("fps", ""), "--fps", 0, 1e6);
  require_valid_frame_rate(fps, {{}, {}, "--fps"});
  return fps;
}

std::vector<std::string> Arguments::all(const std::string& name) const {
  std::vector<std::string> list;
  const auto range = values_.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) list.push_back(it->second);
  return list;
}

}  // namespace mien::cli
