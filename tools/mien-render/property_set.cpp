#include "property_set.hpp"

namespace mien::render {

int Property::dimension() const {
  switch (type) {
    case PropertyType::integer: return static_cast<int>(ints.size());
    case PropertyType::real: return static_cast<int>(doubles.size());
    case PropertyType::string: return static_cast<int>(strings.size());
    case PropertyType::pointer: return static_cast<int>(pointers.size());
  }
  return 0;
}

PropertySet::PropertySet() = default;

PropertySet::PropertySet(const PropertySet& other) {
  std::lock_guard<std::mutex> lock(other.mutex_);
  properties_ = other.properties_;
  defaults_ = other.defaults_;
}

PropertySet& PropertySet::operator=(const PropertySet& other) {
  if (this == &other) return *this;
  std::scoped_lock lock(mutex_, other.mutex_);
  properties_ = other.properties_;
  defaults_ = other.defaults_;
  return *this;
}

PropertySet* PropertySet::from(OfxPropertySetHandle handle) {
  auto* set = reinterpret_cast<PropertySet*>(handle);
  return set && set->magic_ == kMagic ? set : nullptr;
}

namespace {

template <typename T>
Property make(PropertyType type, std::vector<T> values);
template <>
Property make(PropertyType type, std::vector<int> values) {
  Property p;
  p.type = type;
  p.ints = std::move(values);
  return p;
}
template <>
Property make(PropertyType type, std::vector<double> values) {
  Property p;
  p.type = type;
  p.doubles = std::move(values);
  return p;
}
template <>
Property make(PropertyType type, std::vector<std::string> values) {
  Property p;
  p.type = type;
  p.strings = std::move(values);
  return p;
}
template <>
Property make(PropertyType type, std::vector<void*> values) {
  Property p;
  p.type = type;
  p.pointers = std::move(values);
  return p;
}

}  // namespace

#define MIEN_SET(NAME, TYPE, VALUES)                           \
  std::lock_guard<std::mutex> lock(mutex_);                    \
  Property p = make(TYPE, std::move(VALUES));                  \
  if (!defaults_.count(NAME)) defaults_[NAME] = p;             \
  properties_[NAME] = std::move(p);

void PropertySet::set_int(const std::string& name, std::vector<int> values) {
  MIEN_SET(name, PropertyType::integer, values)
}
void PropertySet::set_double(const std::string& name, std::vector<double> values) {
  MIEN_SET(name, PropertyType::real, values)
}
void PropertySet::set_string(const std::string& name, std::vector<std::string> values) {
  MIEN_SET(name, PropertyType::string, values)
}
void PropertySet::set_pointer(const std::string& name, std::vector<void*> values) {
  MIEN_SET(name, PropertyType::pointer, values)
}
#undef MIEN_SET

bool PropertySet::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return properties_.count(name) > 0;
}

int PropertySet::get_int(const std::string& name, int index, int fallback) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end()) return fallback;
  const Property& p = it->second;
  if (p.type == PropertyType::integer && index < static_cast<int>(p.ints.size()))
    return p.ints[index];
  if (p.type == PropertyType::real && index < static_cast<int>(p.doubles.size()))
    return static_cast<int>(p.doubles[index]);
  return fallback;
}

double PropertySet::get_double(const std::string& name, int index, double fallback) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end()) return fallback;
  const Property& p = it->second;
  if (p.type == PropertyType::real && index < static_cast<int>(p.doubles.size()))
    return p.doubles[index];
  if (p.type == PropertyType::integer && index < static_cast<int>(p.ints.size()))
    return p.ints[index];
  return fallback;
}

std::string PropertySet::get_string(const std::string& name, int index,
                                    const std::string& fallback) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end() || it->second.type != PropertyType::string ||
      index >= static_cast<int>(it->second.strings.size()))
    return fallback;
  return it->second.strings[index];
}

void* PropertySet::get_pointer(const std::string& name, int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end() || it->second.type != PropertyType::pointer ||
      index >= static_cast<int>(it->second.pointers.size()))
    return nullptr;
  return it->second.pointers[index];
}

std::vector<std::string> PropertySet::get_strings(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end() || it->second.type != PropertyType::string) return {};
  return it->second.strings;
}

std::vector<double> PropertySet::get_doubles(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end()) return {};
  if (it->second.type == PropertyType::real) return it->second.doubles;
  if (it->second.type == PropertyType::integer)
    return std::vector<double>(it->second.ints.begin(), it->second.ints.end());
  return {};
}

int PropertySet::dimension(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  return it == properties_.end() ? 0 : it->second.dimension();
}

// `create`: a setter may introduce a property the host did not know (plug-ins describe
// themselves with properties of their own extensions), or retype one the host created
// with another type. A getter may not.
template <typename Fn>
OfxStatus PropertySet::with_property(const char* name, bool create, PropertyType type, Fn&& fn) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end()) {
    if (!create) return kOfxStatErrUnknown;
    Property p;
    p.type = type;
    it = properties_.emplace(name, p).first;
  } else if (it->second.type != type) {
    if (!create) return kOfxStatErrValue;
    Property p;
    p.type = type;
    it->second = p;
  }
  return fn(it->second);
}

OfxStatus PropertySet::reset(const char* name) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = properties_.find(name);
  if (it == properties_.end()) return kOfxStatErrUnknown;
  auto d = defaults_.find(name);
  if (d != defaults_.end()) it->second = d->second;
  return kOfxStatOK;
}

namespace {

template <typename T>
std::vector<T>& values_of(Property& p);
template <>
std::vector<int>& values_of(Property& p) { return p.ints; }
template <>
std::vector<double>& values_of(Property& p) { return p.doubles; }
template <>
std::vector<std::string>& values_of(Property& p) { return p.strings; }
template <>
std::vector<void*>& values_of(Property& p) { return p.pointers; }

template <typename Stored, typename In>
OfxStatus set_one(OfxPropertySetHandle handle, const char* name, int index, In value,
                  PropertyType type) {
  PropertySet* set = PropertySet::from(handle);
  if (!set) return kOfxStatErrBadHandle;
  if (index < 0) return kOfxStatErrBadIndex;
  return set->with_property(name, true, type, [&](Property& p) {
    auto& v = values_of<Stored>(p);
    if (index >= static_cast<int>(v.size())) v.resize(index + 1);
    v[index] = Stored(value);
    return kOfxStatOK;
  });
}

template <typename Stored, typename In>
OfxStatus set_n(OfxPropertySetHandle handle, const char* name, int count, const In* values,
                PropertyType type) {
  PropertySet* set = PropertySet::from(handle);
  if (!set) return kOfxStatErrBadHandle;
  if (count < 0 || (count > 0 && !values)) return kOfxStatErrBadIndex;
  return set->with_property(name, true, type, [&](Property& p) {
    auto& v = values_of<Stored>(p);
    if (count > static_cast<int>(v.size())) v.resize(count);
    for (int i = 0; i < count; ++i) v[i] = Stored(values[i]);
    return kOfxStatOK;
  });
}

template <typename Stored, typename Out, typename Convert>
OfxStatus get_n(OfxPropertySetHandle handle, const char* name, int first, int count, Out* out,
                PropertyType type, Convert convert) {
  PropertySet* set = PropertySet::from(handle);
  if (!set) return kOfxStatErrBadHandle;
  if (!out || first < 0 || count < 0) return kOfxStatErrBadIndex;
  return set->with_property(name, false, type, [&](Property& p) {
    auto& v = values_of<Stored>(p);
    if (first + count > static_cast<int>(v.size())) return kOfxStatErrBadIndex;
    for (int i = 0; i < count; ++i) out[i] = convert(v[first + i]);
    return kOfxStatOK;
  });
}

const auto same = [](auto& v) { return v; };
// The strings stay owned by the set; valid until the property changes (as specified).
const auto c_string = [](std::string& s) { return const_cast<char*>(s.c_str()); };

OfxStatus prop_set_pointer(OfxPropertySetHandle h, const char* n, int i, void* v) {
  return set_one<void*>(h, n, i, v, PropertyType::pointer);
}
OfxStatus prop_set_string(OfxPropertySetHandle h, const char* n, int i, const char* v) {
  return set_one<std::string>(h, n, i, v ? v : "", PropertyType::string);
}
OfxStatus prop_set_double(OfxPropertySetHandle h, const char* n, int i, double v) {
  return set_one<double>(h, n, i, v, PropertyType::real);
}
OfxStatus prop_set_int(OfxPropertySetHandle h, const char* n, int i, int v) {
  return set_one<int>(h, n, i, v, PropertyType::integer);
}
OfxStatus prop_set_pointer_n(OfxPropertySetHandle h, const char* n, int c, void* const* v) {
  return set_n<void*>(h, n, c, v, PropertyType::pointer);
}
OfxStatus prop_set_string_n(OfxPropertySetHandle h, const char* n, int c, const char* const* v) {
  if (v)
    for (int i = 0; i < c; ++i)
      if (!v[i]) return kOfxStatErrValue;
  return set_n<std::string>(h, n, c, v, PropertyType::string);
}
OfxStatus prop_set_double_n(OfxPropertySetHandle h, const char* n, int c, const double* v) {
  return set_n<double>(h, n, c, v, PropertyType::real);
}
OfxStatus prop_set_int_n(OfxPropertySetHandle h, const char* n, int c, const int* v) {
  return set_n<int>(h, n, c, v, PropertyType::integer);
}
OfxStatus prop_get_pointer(OfxPropertySetHandle h, const char* n, int i, void** v) {
  return get_n<void*>(h, n, i, 1, v, PropertyType::pointer, same);
}
OfxStatus prop_get_string(OfxPropertySetHandle h, const char* n, int i, char** v) {
  return get_n<std::string>(h, n, i, 1, v, PropertyType::string, c_string);
}
OfxStatus prop_get_double(OfxPropertySetHandle h, const char* n, int i, double* v) {
  return get_n<double>(h, n, i, 1, v, PropertyType::real, same);
}
OfxStatus prop_get_int(OfxPropertySetHandle h, const char* n, int i, int* v) {
  return get_n<int>(h, n, i, 1, v, PropertyType::integer, same);
}
OfxStatus prop_get_pointer_n(OfxPropertySetHandle h, const char* n, int c, void** v) {
  return get_n<void*>(h, n, 0, c, v, PropertyType::pointer, same);
}
OfxStatus prop_get_string_n(OfxPropertySetHandle h, const char* n, int c, char** v) {
  return get_n<std::string>(h, n, 0, c, v, PropertyType::string, c_string);
}
OfxStatus prop_get_double_n(OfxPropertySetHandle h, const char* n, int c, double* v) {
  return get_n<double>(h, n, 0, c, v, PropertyType::real, same);
}
OfxStatus prop_get_int_n(OfxPropertySetHandle h, const char* n, int c, int* v) {
  return get_n<int>(h, n, 0, c, v, PropertyType::integer, same);
}
OfxStatus prop_reset(OfxPropertySetHandle h, const char* n) {
  PropertySet* set = PropertySet::from(h);
  return set ? set->reset(n) : kOfxStatErrBadHandle;
}
OfxStatus prop_get_dimension(OfxPropertySetHandle h, const char* n, int* count) {
  PropertySet* set = PropertySet::from(h);
  if (!set) return kOfxStatErrBadHandle;
  if (!n || !set->has(n)) return kOfxStatErrUnknown;
  if (count) *count = set->dimension(n);
  return kOfxStatOK;
}

const OfxPropertySuiteV1 kSuite = {
    prop_set_pointer,   prop_set_string,   prop_set_double,   prop_set_int,
    prop_set_pointer_n, prop_set_string_n, prop_set_double_n, prop_set_int_n,
    prop_get_pointer,   prop_get_string,   prop_get_double,   prop_get_int,
    prop_get_pointer_n, prop_get_string_n, prop_get_double_n, prop_get_int_n,
    prop_reset,         prop_get_dimension,
};

}  // namespace

const OfxPropertySuiteV1* property_suite() { return &kSuite; }

}  // namespace mien::render
