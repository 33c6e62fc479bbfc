#include "mien/ofx/property_set.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

namespace {

void checked(OfxStatus status, const char* call, const char* name) {
  if (status != kOfxStatOK)
    throw StatusError(status, std::string(call) + "(" + name + ") failed with status " +
                                  std::to_string(status));
}

}  // namespace

void PropertySet::set_string(const char* name, const std::string& value, int index) const {
  checked(property_suite().propSetString(handle_, name, index, value.c_str()), "propSetString", name);
}

void PropertySet::set_strings(const char* name, const std::vector<std::string>& values) const {
  for (size_t i = 0; i < values.size(); ++i) set_string(name, values[i], static_cast<int>(i));
}

void PropertySet::set_int(const char* name, int value, int index) const {
  checked(property_suite().propSetInt(handle_, name, index, value), "propSetInt", name);
}

void PropertySet::set_double(const char* name, double value, int index) const {
  checked(property_suite().propSetDouble(handle_, name, index, value), "propSetDouble", name);
}

void PropertySet::set_doubles(const char* name, const std::vector<double>& values) const {
  checked(property_suite().propSetDoubleN(handle_, name, static_cast<int>(values.size()), values.data()),
          "propSetDoubleN", name);
}

void PropertySet::set_pointer(const char* name, void* value, int index) const {
  checked(property_suite().propSetPointer(handle_, name, index, value), "propSetPointer", name);
}

std::string PropertySet::get_string(const char* name, int index) const {
  char* value = nullptr;
  checked(property_suite().propGetString(handle_, name, index, &value), "propGetString", name);
  return value ? value : "";
}

int PropertySet::get_int(const char* name, int index) const {
  int value = 0;
  checked(property_suite().propGetInt(handle_, name, index, &value), "propGetInt", name);
  return value;
}

double PropertySet::get_double(const char* name, int index) const {
  double value = 0;
  checked(property_suite().propGetDouble(handle_, name, index, &value), "propGetDouble", name);
  return value;
}

void* PropertySet::get_pointer(const char* name, int index) const {
  void* value = nullptr;
  checked(property_suite().propGetPointer(handle_, name, index, &value), "propGetPointer", name);
  return value;
}

std::vector<int> PropertySet::get_ints(const char* name, int count) const {
  std::vector<int> values(count);
  checked(property_suite().propGetIntN(handle_, name, count, values.data()), "propGetIntN", name);
  return values;
}

std::vector<double> PropertySet::get_doubles(const char* name, int count) const {
  std::vector<double> values(count);
  checked(property_suite().propGetDoubleN(handle_, name, count, values.data()), "propGetDoubleN", name);
  return values;
}

int PropertySet::dimension(const char* name) const {
  int count = 0;
  checked(property_suite().propGetDimension(handle_, name, &count), "propGetDimension", name);
  return count;
}

std::string PropertySet::get_string_or(const char* name, const std::string& fallback, int index) const {
  char* value = nullptr;
  if (property_suite().propGetString(handle_, name, index, &value) != kOfxStatOK || !value) return fallback;
  return value;
}

int PropertySet::get_int_or(const char* name, int fallback, int index) const {
  int value = 0;
  return property_suite().propGetInt(handle_, name, index, &value) == kOfxStatOK ? value : fallback;
}

double PropertySet::get_double_or(const char* name, double fallback, int index) const {
  double value = 0;
  return property_suite().propGetDouble(handle_, name, index, &value) == kOfxStatOK ? value : fallback;
}

}  // namespace mien::ofx
