// A small command-line parser for the subcommands: `--name value` options, `--flag`
// switches and positional arguments, with errors that name the option.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace mien::cli {

class Arguments {
 public:
  // `options` take a value, `flags` do not; anything else starting with "--" is an error.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
            const std::set<std::string>& flags = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  std::string require(const std::string& name) const;
  int get_int(const std::string& name, int fallback) const;
  double get_double(const std::string& name, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // All values of an option given several times (e.g. --expression a=1 --expression b=0.5).
  std::vector<std::string> all(const std::string& name) const;

 private:
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace mien::cli
