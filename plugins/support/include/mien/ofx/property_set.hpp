// A property set handle with typed accessors over the property suite. Getters throw
// StatusError when the property is missing; the *_or variants return a fallback instead
// (hosts differ in which optional properties they set).
#pragma once

#include <string>
#include <vector>

#include "ofxProperty.h"

namespace mien::ofx {

class PropertySet {
 public:
  PropertySet() = default;
  explicit PropertySet(OfxPropertySetHandle handle) : handle_(handle) {}
  OfxPropertySetHandle handle() const { return handle_; }
  explicit operator bool() const { return handle_ != nullptr; }

  void set_string(const char* name, const std::string& value, int index = 0) const;
  void set_strings(const char* name, const std::vector<std::string>& values) const;
  void set_int(const char* name, int value, int index = 0) const;
  void set_double(const char* name, double value, int index = 0) const;
  void set_doubles(const char* name, const std::vector<double>& values) const;
  void set_pointer(const char* name, void* value, int index = 0) const;

  std::string get_string(const char* name, int index = 0) const;
  int get_int(const char* name, int index = 0) const;
  double get_double(const char* name, int index = 0) const;
  void* get_pointer(const char* name, int index = 0) const;
  std::vector<int> get_ints(const char* name, int count) const;
  std::vector<double> get_doubles(const char* name, int count) const;
  int dimension(const char* name) const;

  std::string get_string_or(const char* name, const std::string& fallback, int index = 0) const;
  int get_int_or(const char* name, int fallback, int index = 0) const;
  double get_double_or(const char* name, double fallback, int index = 0) const;

 private:
  OfxPropertySetHandle handle_ = nullptr;
};

}  // namespace mien::ofx
