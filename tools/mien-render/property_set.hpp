// The host's property sets: named, typed, multi-dimensional values behind every
// OfxPropertySetHandle the host hands out, and the property suite over them.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "ofxProperty.h"

namespace mien::render {

enum class PropertyType { integer, real, string, pointer };

struct Property {
  PropertyType type = PropertyType::integer;
  std::vector<int> ints;
  std::vector<double> doubles;
  std::vector<std::string> strings;
  std::vector<void*> pointers;
  int dimension() const;
};

class PropertySet {
 public:
  PropertySet();
  PropertySet(const PropertySet& other);
  PropertySet& operator=(const PropertySet& other);

  OfxPropertySetHandle handle() { return reinterpret_cast<OfxPropertySetHandle>(this); }
  // nullptr when `handle` is not one of ours (a stale or foreign pointer).
  static PropertySet* from(OfxPropertySetHandle handle);

  // Host-side setters replace the whole property.
  void set_int(const std::string& name, std::vector<int> values);
  void set_double(const std::string& name, std::vector<double> values);
  void set_string(const std::string& name, std::vector<std::string> values);
  void set_pointer(const std::string& name, std::vector<void*> values);

  bool has(const std::string& name) const;
  // Host-side getters: the fallback when the property is absent or shorter than index;
  // ints and doubles convert to each other (plug-ins are not always careful).
  int get_int(const std::string& name, int index, int fallback) const;
  double get_double(const std::string& name, int index, double fallback) const;
  std::string get_string(const std::string& name, int index, const std::string& fallback) const;
  void* get_pointer(const std::string& name, int index) const;
  std::vector<std::string> get_strings(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name) const;
  int dimension(const std::string& name) const;  // 0 when absent

  // What the property suite does, with its status codes.
  template <typename Fn>
  OfxStatus with_property(const char* name, bool create, PropertyType type, Fn&& fn);
  OfxStatus reset(const char* name);

 private:
  static constexpr unsigned kMagic = 0x0f3a9e51u;
  unsigned magic_ = kMagic;
  mutable std::mutex mutex_;
  std::map<std::string, Property> properties_;
  std::map<std::string, Property> defaults_;  // the first value each property had, for reset
};

const OfxPropertySuiteV1* property_suite();

}  // namespace mien::render
