// Parameter suite: definition in the describe actions, values (current, at a time, their
// derivative and integral) and key frames in instances.
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstring>

#include "action_context.hpp"
#include "host.hpp"
#include "host_objects.hpp"
#include "suites.hpp"

namespace mien::render {

namespace {

bool known_type(const std::string& t) {
  for (const char* type :
       {kOfxParamTypeInteger, kOfxParamTypeDouble, kOfxParamTypeBoolean, kOfxParamTypeChoice,
        kOfxParamTypeRGBA, kOfxParamTypeRGB, kOfxParamTypeDouble2D, kOfxParamTypeInteger2D,
        kOfxParamTypeDouble3D, kOfxParamTypeInteger3D, kOfxParamTypeString, kOfxParamTypeCustom,
        kOfxParamTypeGroup, kOfxParamTypePage, kOfxParamTypePushButton})
    if (t == type) return true;
  return false;
}

// The specification's defaults for a new parameter of `param`'s type.
void set_param_defaults(Param& param) {
  PropertySet& p = param.props();
  const std::string& name = param.name();
  p.set_string(kOfxPropType, {kOfxTypeParameter});
  p.set_string(kOfxPropName, {name});
  p.set_string(kOfxPropLabel, {name});
  p.set_string(kOfxPropShortLabel, {name});
  p.set_string(kOfxPropLongLabel, {name});
  p.set_string(kOfxParamPropType, {param.type()});
  p.set_string(kOfxParamPropScriptName, {name});
  p.set_int(kOfxParamPropSecret, {0});
  p.set_string(kOfxParamPropHint, {""});
  p.set_string(kOfxParamPropParent, {""});
  p.set_int(kOfxParamPropEnabled, {1});
  p.set_int(kOfxParamPropCanUndo, {1});
  p.set_pointer(kOfxParamPropDataPtr, {nullptr});
  const int n = param.dimension();
  if (n > 0 || param.is_text()) {
    const bool numeric = n > 0 && param.type() != kOfxParamTypeBoolean &&
                         param.type() != kOfxParamTypeChoice;
    p.set_int(kOfxParamPropAnimates, {numeric ? 1 : 0});
    p.set_int(kOfxParamPropIsAnimating, {0});
    p.set_int(kOfxParamPropIsAutoKeying, {0});
    p.set_int(kOfxParamPropPersistant, {1});
    p.set_int(kOfxParamPropEvaluateOnChange, {1});
    p.set_int(kOfxParamPropPluginMayWrite, {0});
    p.set_string(kOfxParamPropCacheInvalidation, {kOfxParamInvalidateValueChange});
  }
  if (param.is_text()) {
    p.set_string(kOfxParamPropDefault, {""});
    p.set_string(kOfxParamPropStringMode, {kOfxParamStringIsSingleLine});
    p.set_int(kOfxParamPropStringFilePathExists, {1});
  } else if (param.is_integer()) {
    p.set_int(kOfxParamPropDefault, std::vector<int>(n, 0));
    if (param.type() == kOfxParamTypeChoice) p.set_string(kOfxParamPropChoiceOption, {});
    if (param.type() != kOfxParamTypeBoolean && param.type() != kOfxParamTypeChoice) {
      p.set_int(kOfxParamPropMin, std::vector<int>(n, INT_MIN));
      p.set_int(kOfxParamPropMax, std::vector<int>(n, INT_MAX));
      p.set_int(kOfxParamPropDisplayMin, std::vector<int>(n, INT_MIN));
      p.set_int(kOfxParamPropDisplayMax, std::vector<int>(n, INT_MAX));
    }
  } else if (n > 0) {
    p.set_double(kOfxParamPropDefault, std::vector<double>(n, 0.0));
    p.set_double(kOfxParamPropMin, std::vector<double>(n, -DBL_MAX));
    p.set_double(kOfxParamPropMax, std::vector<double>(n, DBL_MAX));
    p.set_double(kOfxParamPropDisplayMin, std::vector<double>(n, -DBL_MAX));
    p.set_double(kOfxParamPropDisplayMax, std::vector<double>(n, DBL_MAX));
    p.set_double(kOfxParamPropIncrement, {1.0});
    p.set_int(kOfxParamPropDigits, {2});
    p.set_string(kOfxParamPropDoubleType, {kOfxParamDoubleTypePlain});
    // Stated, so that plug-ins see this host reads it (openfx-misc's Transform, CornerPin).
    p.set_string(kOfxParamPropDefaultCoordinateSystem, {kOfxParamCoordinatesCanonical});
  }
  if (n >= 2 && param.type() != kOfxParamTypeRGB && param.type() != kOfxParamTypeRGBA)
    p.set_string(kOfxParamPropDimensionLabel,
                 n == 2 ? std::vector<std::string>{"x", "y"}
                        : std::vector<std::string>{"x", "y", "z"});
  if (param.type() == kOfxParamTypePage) p.set_string(kOfxParamPropPageChild, {});
}

// The time "current value" means: the time of the action being run.
double current_time() {
  if (ActionContext* context = current_action())
    if (context->time) return *context->time;
  double first = 0, last = 0;
  timeline_bounds(&first, &last);
  return first;
}

OfxStatus write_out(Param& param, const std::vector<double>& value, va_list args) {
  if (param.is_text()) {
    const char** out = va_arg(args, const char**);
    if (!out) return kOfxStatErrValue;
    // Stays valid until the value changes, as for strings from the property suite.
    *out = param.text_c_str();
    return kOfxStatOK;
  }
  const int n = param.dimension();
  if (n == 0) return kOfxStatErrUnsupported;
  for (int i = 0; i < n; ++i) {
    const double v = i < static_cast<int>(value.size()) ? value[i] : 0.0;
    if (param.is_integer()) {
      int* out = va_arg(args, int*);
      if (!out) return kOfxStatErrValue;
      *out = static_cast<int>(std::lround(v));
    } else {
      double* out = va_arg(args, double*);
      if (!out) return kOfxStatErrValue;
      *out = v;
    }
  }
  return kOfxStatOK;
}

OfxStatus read_in(Param& param, va_list args, std::vector<double>* value, std::string* text) {
  if (param.is_text()) {
    const char* in = va_arg(args, const char*);
    *text = in ? in : "";
    return kOfxStatOK;
  }
  const int n = param.dimension();
  if (n == 0) return kOfxStatErrUnsupported;
  value->resize(n);
  for (int i = 0; i < n; ++i)
    (*value)[i] = param.is_integer() ? va_arg(args, int) : va_arg(args, double);
  return kOfxStatOK;
}

Param* instance_param(OfxParamHandle handle) {
  Param* param = Param::from(handle);
  return param;
}

OfxStatus param_define(OfxParamSetHandle set_handle, const char* type, const char* name,
                       OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set || !set->owner() || set->owner()->kind() == Effect::Kind::instance || !name || !type)
    return kOfxStatErrBadHandle;
  if (set->find(name)) return kOfxStatErrExists;
  if (!known_type(type)) return kOfxStatErrUnknown;
  Param* param = set->add(type, name);
  set_param_defaults(*param);
  if (props) *props = param->props().handle();
  return kOfxStatOK;
}

OfxStatus param_get_handle(OfxParamSetHandle set_handle, const char* name, OfxParamHandle* out,
                           OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set || !name || !out) return kOfxStatErrBadHandle;
  Param* param = set->find(name);
  if (!param) return kOfxStatErrUnknown;
  *out = param->handle();
  if (props) *props = param->props().handle();
  return kOfxStatOK;
}

OfxStatus param_set_get_property_set(OfxParamSetHandle set_handle, OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set || !props || !set->owner()) return kOfxStatErrBadHandle;
  *props = set->owner()->props().handle();
  return kOfxStatOK;
}

OfxStatus param_get_property_set(OfxParamHandle handle, OfxPropertySetHandle* props) {
  Param* param = Param::from(handle);
  if (!param || !props) return kOfxStatErrBadHandle;
  *props = param->props().handle();
  return kOfxStatOK;
}

OfxStatus param_get_value(OfxParamHandle handle, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, handle);
  const OfxStatus status = write_out(*param, param->value_at(current_time()), args);
  va_end(args);
  return status;
}

OfxStatus param_get_value_at_time(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, time);
  const OfxStatus status = write_out(*param, param->value_at(time), args);
  va_end(args);
  return status;
}

bool is_double_valued(const Param& param) {
  return param.dimension() > 0 && !param.is_integer();
}

// Values are piecewise linear in time, so a central difference a little off the keys
// is exact away from them and the one-sided slope at them.
OfxStatus param_get_derivative(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  if (!is_double_valued(*param)) return kOfxStatErrUnsupported;
  constexpr double h = 1e-4;
  const auto a = param->value_at(time - h);
  const auto b = param->value_at(time + h);
  std::vector<double> d(a.size());
  for (size_t i = 0; i < d.size(); ++i) d[i] = (b[i] - a[i]) / (2 * h);
  va_list args;
  va_start(args, time);
  const OfxStatus status = write_out(*param, d, args);
  va_end(args);
  return status;
}

// Trapezoids between the key times inside [t1, t2]: exact for piecewise linear values.
OfxStatus param_get_integral(OfxParamHandle handle, OfxTime t1, OfxTime t2, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  if (!is_double_valued(*param)) return kOfxStatErrUnsupported;
  const double lo = std::min(t1, t2), hi = std::max(t1, t2);
  std::vector<double> times{lo};
  for (const auto& key : param->keys())
    if (key.first > lo && key.first < hi) times.push_back(key.first);
  times.push_back(hi);
  std::vector<double> sum(param->dimension(), 0.0);
  for (size_t k = 1; k < times.size(); ++k) {
    const auto a = param->value_at(times[k - 1]);
    const auto b = param->value_at(times[k]);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += 0.5 * (a[i] + b[i]) * (times[k] - times[k - 1]);
  }
  if (t2 < t1)
    for (double& s : sum) s = -s;
  va_list args;
  va_start(args, t2);
  const OfxStatus status = write_out(*param, sum, args);
  va_end(args);
  return status;
}

OfxStatus param_set_value(OfxParamHandle handle, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::vector<double> value;
  std::string text;
  va_list args;
  va_start(args, handle);
  const OfxStatus status = read_in(*param, args, &value, &text);
  va_end(args);
  if (status != kOfxStatOK) return status;
  if (param->is_text()) {
    param->set_text(text);
  } else if (!param->keys().empty()) {
    param->set_key(current_time(), value);  // an animated value changes at the current time
  } else {
    param->set_value(value);
  }
  return kOfxStatOK;
}

OfxStatus param_set_value_at_time(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::vector<double> value;
  std::string text;
  va_list args;
  va_start(args, time);
  const OfxStatus status = read_in(*param, args, &value, &text);
  va_end(args);
  if (status != kOfxStatOK) return status;
  if (param->is_text()) {
    param->set_text(text);  // strings do not animate on this host
  } else {
    param->set_key(time, value);
  }
  return kOfxStatOK;
}

OfxStatus param_get_num_keys(OfxParamHandle handle, unsigned int* count) {
  Param* param = instance_param(handle);
  if (!param || !count) return kOfxStatErrBadHandle;
  *count = static_cast<unsigned>(param->keys().size());
  return kOfxStatOK;
}

OfxStatus param_get_key_time(OfxParamHandle handle, unsigned int nth, OfxTime* time) {
  Param* param = instance_param(handle);
  if (!param || !time) return kOfxStatErrBadHandle;
  const auto keys = param->keys();
  if (nth >= keys.size()) return kOfxStatErrBadIndex;
  *time = std::next(keys.begin(), nth)->first;
  return kOfxStatOK;
}

OfxStatus param_get_key_index(OfxParamHandle handle, OfxTime time, int direction, int* index) {
  Param* param = instance_param(handle);
  if (!param || !index) return kOfxStatErrBadHandle;
  const auto keys = param->keys();
  *index = -1;
  int i = 0;
  for (const auto& key : keys) {
    const bool match = direction == 0   ? std::abs(key.first - time) < 1e-6
                       : direction > 0 ? key.first > time
                                       : key.first < time;
    if (match) {
      *index = i;
      if (direction >= 0) break;  // first after; for "before" keep the last one
    }
    ++i;
  }
  return *index >= 0 ? kOfxStatOK : kOfxStatFailed;
}

OfxStatus param_delete_key(OfxParamHandle handle, OfxTime time) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  auto keys = param->keys();
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    if (std::abs(it->first - time) < 1e-6) {
      if (keys.size() == 1) param->set_value(it->second);  // the value stays, unanimated
      keys.erase(it);
      param->set_keys(keys);
      return kOfxStatOK;
    }
  }
  return kOfxStatErrBadIndex;
}

OfxStatus param_delete_all_keys(OfxParamHandle handle) {
  Param* param = instance_param(handle);
  if (!param) return kOfxStatErrBadHandle;
  param->set_value(param->value_at(current_time()));
  param->set_keys({});
  return kOfxStatOK;
}

OfxStatus param_copy(OfxParamHandle to_handle, OfxParamHandle from_handle, OfxTime offset,
                     const OfxRangeD* range) {
  Param* to = instance_param(to_handle);
  Param* from = instance_param(from_handle);
  if (!to || !from) return kOfxStatErrBadHandle;
  if (to->type() != from->type()) return kOfxStatErrValue;
  to->set_text(from->text());
  to->set_value(from->value_at(current_time()));
  std::map<double, std::vector<double>> keys;
  const bool all = !range || (range->min == 0 && range->max == 0);
  for (const auto& key : from->keys())
    if (all || (key.first >= range->min && key.first <= range->max))
      keys[key.first + offset] = key.second;
  to->set_keys(keys);
  return kOfxStatOK;
}

// Undo blocks mean nothing in a batch render.
OfxStatus param_edit_begin(OfxParamSetHandle set, const char*) {
  return ParamSet::from(set) ? kOfxStatOK : kOfxStatErrBadHandle;
}
OfxStatus param_edit_end(OfxParamSetHandle set) {
  return ParamSet::from(set) ? kOfxStatOK : kOfxStatErrBadHandle;
}

const OfxParameterSuiteV1 kSuite = {
    param_define,         param_get_handle,        param_set_get_property_set,
    param_get_property_set, param_get_value,       param_get_value_at_time,
    param_get_derivative, param_get_integral,      param_set_value,
    param_set_value_at_time, param_get_num_keys,   param_get_key_time,
    param_get_key_index,  param_delete_key,        param_delete_all_keys,
    param_copy,           param_edit_begin,        param_edit_end,
};

}  // namespace

const OfxParameterSuiteV1* parameter_suite() { return &kSuite; }

}  // namespace mien::render
