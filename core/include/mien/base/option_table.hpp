// One description per option of a stage: the name hosts and sidecars know it by, the command
// line's flag, a label, its unit, one sentence of help, its default (the options struct's own)
// and the range it accepts. From the table come the stage's validate(), the command line's
// flags and help lines (tools/mien/option_flags.hpp) and the node's parameters
// (plugins/support mien/ofx/option_params.hpp), so that no front end states a range of its own
// (docs/architecture.md, "Adding an option").
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mien/base/error.hpp"

namespace mien {

enum class OptionKind { real, integer, choice };

// Where an option is offered besides validate() and the sidecar, which see every option.
// Options no user needs to set (a stopping tolerance, the landmark groups' weights) are
// recorded only, so that a sidecar still says everything its result was made with.
enum OptionFronts : unsigned {
  kRecordedOnly = 0,
  kOnCommandLine = 1u << 0,
  kInNode = 1u << 1,
  kEveryFront = kOnCommandLine | kInNode,
};

template <typename Options>
struct OptionDescription {
  // snake_case: the sidecar's key, the field validate() names and, unless `param` says
  // otherwise, the OFX parameter's name.
  const char* name = "";
  const char* flag = "";   // the command line's flag without its "--"
  const char* label = "";  // the node's label
  const char* unit = "";   // "cm", "px", "x face size"; "" when it has none
  const char* help = "";   // one sentence: the command line's help line and the node's hint
  OptionKind kind = OptionKind::real;
  double low = 0, high = 0;  // real, integer: the values accepted, inclusive
  // real, integer: the node's slider, inside [low, high] (hosts let users type beyond it).
  double display_low = 0, display_high = 0;
  std::vector<std::string> choices;           // choice: the names, in the order of their index
  std::function<double(const Options&)> get;  // choice: the index
  std::function<void(Options&, double)> set;
  unsigned fronts = kEveryFront;
  // The node's parameter's name where it is not `name`: kept from before the table, so that
  // saved projects and graphs still load. "" for `name`.
  const char* param = "";

  double default_value() const { return get(Options{}); }
  const char* param_name() const { return *param ? param : name; }
  bool on_command_line() const { return (fronts & kOnCommandLine) != 0; }
  bool in_node() const { return (fronts & kInNode) != 0; }

  // Modifiers for the table's entries: `real_option(...).offered(kOnCommandLine)`.
  OptionDescription offered(unsigned where) const {
    OptionDescription d = *this;
    d.fronts = where;
    return d;
  }
  OptionDescription known_in_node_as(const char* param_name) const {
    OptionDescription d = *this;
    d.param = param_name;
    return d;
  }
};

template <typename Options>
using OptionTable = std::vector<OptionDescription<Options>>;

// The words of a description; the helpers below add the kind, the range and the field.
template <typename Options>
OptionDescription<Options> described(const char* name, const char* flag, const char* label,
                                     const char* unit, const char* help) {
  OptionDescription<Options> d;
  d.name = name, d.flag = flag, d.label = label, d.unit = unit, d.help = help;
  return d;
}

// A real number option bound to a field; the slider spans [display_low, display_high].
template <typename Options>
OptionDescription<Options> real_option(const char* name, const char* flag, const char* label,
                                       const char* unit, const char* help, double Options::*field,
                                       double low, double high, double display_low,
                                       double display_high) {
  OptionDescription<Options> d = described<Options>(name, flag, label, unit, help);
  d.kind = OptionKind::real;
  d.low = low, d.high = high, d.display_low = display_low, d.display_high = display_high;
  d.get = [field](const Options& o) { return o.*field; };
  d.set = [field](Options& o, double v) { o.*field = v; };
  return d;
}

// The same for a field of a part of the options (`&RetimeOptions::speed, &Speed::max_speed`).
template <typename Options, typename Part>
OptionDescription<Options> real_option(const char* name, const char* flag, const char* label,
                                       const char* unit, const char* help, Part Options::*part,
                                       double Part::*field, double low, double high,
                                       double display_low, double display_high) {
  OptionDescription<Options> d = described<Options>(name, flag, label, unit, help);
  d.kind = OptionKind::real;
  d.low = low, d.high = high, d.display_low = display_low, d.display_high = display_high;
  d.get = [part, field](const Options& o) { return o.*part.*field; };
  d.set = [part, field](Options& o, double v) { o.*part.*field = v; };
  return d;
}

template <typename Options>
OptionDescription<Options> integer_option(const char* name, const char* flag, const char* label,
                                          const char* unit, const char* help, int Options::*field,
                                          int low, int high) {
  OptionDescription<Options> d = described<Options>(name, flag, label, unit, help);
  d.kind = OptionKind::integer;
  d.low = d.display_low = low, d.high = d.display_high = high;
  d.get = [field](const Options& o) { return static_cast<double>(o.*field); };
  d.set = [field, name](Options& o, double v) {
    if (!(v >= -2147483648.0 && v <= 2147483647.0))  // NaN included: no int holds it
      throw Error({{}, std::nullopt, name}, "is not a whole number an int holds");
    o.*field = static_cast<int>(v);
  };
  return d;
}

// An enum option: `values` in the order of the choices, named by core's name function.
template <typename Options, typename Enum, typename NameOf>
OptionDescription<Options> choice_option(const char* name, const char* flag, const char* label,
                                         const char* help, Enum Options::*field,
                                         std::vector<Enum> values, NameOf name_of) {
  OptionDescription<Options> d = described<Options>(name, flag, label, "", help);
  d.kind = OptionKind::choice;
  for (Enum value : values) d.choices.emplace_back(name_of(value));
  d.low = d.display_low = 0, d.high = d.display_high = static_cast<double>(values.size()) - 1;
  d.get = [field, values](const Options& o) {
    for (size_t i = 0; i < values.size(); ++i)
      if (values[i] == o.*field) return static_cast<double>(i);
    return -1.0;  // a value outside the table: validate() refuses it
  };
  d.set = [field, values, name](Options& o, double index) {
    if (!(index >= 0 && index < static_cast<double>(values.size())))
      throw Error({{}, std::nullopt, name}, "is not one of the choices");
    o.*field = values[static_cast<size_t>(index)];
  };
  return d;
}

// A number in the shortest form that reads back exactly (0.35, not 0.34999999999999998).
std::string format_option_number(double value);

// The option's value as its table prints it: a choice's name, a number in the shortest form
// that reads back exactly.
template <typename Options>
std::string option_value_text(const OptionDescription<Options>& d, double value) {
  if (d.kind == OptionKind::choice && value >= 0 && value < static_cast<double>(d.choices.size()))
    return d.choices[static_cast<size_t>(value)];
  return format_option_number(value);
}

// Throws mien::Error naming the option when a value is not finite, outside its range, not a
// whole number where one is needed, or not one of the choices. `stage` says whose options.
template <typename Options>
void validate_options(const OptionTable<Options>& table, const Options& options,
                      const char* stage) {
  for (const OptionDescription<Options>& d : table) {
    const double value = d.get(options);
    const bool whole = d.kind != OptionKind::real;
    if (!std::isfinite(value) || value < d.low || value > d.high ||
        (whole && value != std::floor(value)))
      throw Error({{}, std::nullopt, d.name},
                  std::string(stage) + ": " + option_value_text(d, value) + " is outside " +
                      format_option_number(d.low) + "-" + format_option_number(d.high) +
                      (d.kind == OptionKind::choice ? " (not one of the choices)" : ""));
  }
}

// "name=value|..." over every option of `table`, each value exact: a key for caches of what
// the options determine, that a new option joins by being described.
template <typename Options>
std::string options_key(const OptionTable<Options>& table, const Options& options) {
  std::string key;
  for (const auto& d : table)
    key += std::string(d.name) + "=" + format_option_number(d.get(options)) + "|";
  return key;
}

// The description of `name` in `table`; nullptr when it has none.
template <typename Options>
const OptionDescription<Options>* find_option(const OptionTable<Options>& table,
                                              const std::string& name) {
  for (const auto& d : table)
    if (name == d.name) return &d;
  return nullptr;
}

}  // namespace mien
