// Parameters: declaration in describe-in-context, and typed fetching in instances.
// Choices are declared from a table of names (core's enum name tables), so the option
// order and the enum's order cannot drift apart.
#pragma once

#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "mien/ofx/property_set.hpp"
#include "ofxImageEffect.h"
#include "ofxParam.h"

namespace mien::ofx {

class ParamDefiner {
 public:
  explicit ParamDefiner(OfxImageEffectHandle descriptor);

  // The parameter's property set, for what the helpers below do not set.
  PropertySet define(const char* type, const char* name, const std::string& label,
                     const std::string& hint = "") const;
  PropertySet define_double(const char* name, const std::string& label, double value, double min,
                            double max, const std::string& hint = "") const;
  PropertySet define_int(const char* name, const std::string& label, int value, int min, int max,
                         const std::string& hint = "") const;
  PropertySet define_bool(const char* name, const std::string& label, bool value,
                          const std::string& hint = "") const;
  PropertySet define_choice(const char* name, const std::string& label,
                            const std::vector<std::string>& options, int value,
                            const std::string& hint = "") const;
  // mode: kOfxParamStringIsSingleLine, kOfxParamStringIsFilePath, ...
  PropertySet define_string(const char* name, const std::string& label, const std::string& value,
                            const char* mode = kOfxParamStringIsSingleLine,
                            const std::string& hint = "") const;
  PropertySet define_push_button(const char* name, const std::string& label,
                                 const std::string& hint = "") const;

 private:
  OfxParamSetHandle params_ = nullptr;
};

// Options from a table of names, in its order.
template <typename Table>
std::vector<std::string> choice_options(const Table& names) {
  return std::vector<std::string>(std::begin(names), std::end(names));
}

// Options from an enum's values and core's name function for it, e.g.
//   enum_options({FitMethod::joint, FitMethod::per_frame}, fit_method_name)
// so option i is the name core parses and prints for values[i].
template <typename Enum, typename NameOf>
std::vector<std::string> enum_options(std::initializer_list<Enum> values, NameOf name_of) {
  std::vector<std::string> options;
  for (Enum value : values) options.emplace_back(name_of(value));
  return options;
}

// A parameter of an instance, fetched once (in the instance's constructor).
class Param {
 public:
  Param(OfxImageEffectHandle instance, const char* name);
  const std::string& name() const { return name_; }
  // Greys the parameter out in the host's panel or lets it be set again. Cosmetic, so it
  // never throws: a host that refuses leaves the parameter as it was (false).
  bool set_enabled(bool enabled) const noexcept;

 protected:
  OfxParamHandle handle_ = nullptr;
  std::string name_;
};

class DoubleParam : public Param {
 public:
  using Param::Param;
  double value(double time) const;
  // Allowed in instance-changed actions (an analysis writing its result).
  void set_value(double value) const;
};

class IntParam : public Param {
 public:
  using Param::Param;
  int value(double time) const;
  // Allowed in instance-changed actions (an analysis bumping a revision counter).
  void set_value(int value) const;
};

class BoolParam : public Param {
 public:
  using Param::Param;
  bool value(double time) const;
};

class ChoiceParam : public Param {
 public:
  using Param::Param;
  int value(double time) const;  // option index
};

class StringParam : public Param {
 public:
  using Param::Param;
  std::string value(double time) const;
};

}  // namespace mien::ofx
