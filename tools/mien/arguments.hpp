// A small command-line parser for the subcommands: `--name value` options, `--flag`
// switches and positional arguments, with errors that name the option.
//
// The rules (docs/reliability.md, "Command-line numbers"): every option at most once,
// except those a command declares repeatable (--expression, --strength); every number is
// read whole, in its type's range, finite, and within the range the option states, and a
// wrong one is refused naming the option, before any work starts.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mien::cli {

// Thrown by Arguments for `--help` or `-h` where an option could stand, in any command or
// sub-command (`mien seq convert --help`): main prints that command's usage and exits 0.
struct HelpRequested {};

class Arguments {
 public:
  // `options` take a value, `flags` do not; anything else starting with "--" is an error, but
  // `--help` and `-h` throw HelpRequested.
  // Options of `repeatable` may be given several times (read them with all()).
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
            const std::set<std::string>& flags = {}, const std::set<std::string>& repeatable = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  std::string require(const std::string& name) const;
  // The option as a number in [low, high] (inclusive), or `fallback` when absent.
  int get_int(const std::string& name, int fallback, int low, int high) const;
  double get_double(const std::string& name, double fallback, double low, double high) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // All values of an option given several times (e.g. --expression a=1 --expression b=0.5).
  std::vector<std::string> all(const std::string& name) const;

 private:
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// Whole-text number parsing with the checks above; `what` names the option in errors.
int parse_int(const std::string& text, const std::string& what, int low, int high);
double parse_double(const std::string& text, const std::string& what, double low, double high);

// `--fps R`, the one meaning every command gives it (track, fit, retime, edit): the shot's
// frames per second, positive and finite, overriding or supplying the rate the frames or the
// sidecar state. Absent: nothing.
std::optional<double> frame_rate_option(const Arguments& a);

}  // namespace mien::cli
