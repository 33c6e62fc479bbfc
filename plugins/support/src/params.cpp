#include "mien/ofx/params.hpp"

#include "mien/ofx/suites.hpp"

namespace mien::ofx {

ParamDefiner::ParamDefiner(OfxImageEffectHandle descriptor) {
  check(image_effect_suite().getParamSet(descriptor, &params_), "getParamSet");
}

PropertySet ParamDefiner::define(const char* type, const char* name, const std::string& label,
                                 const std::string& hint) const {
  OfxPropertySetHandle props = nullptr;
  check(parameter_suite().paramDefine(params_, type, name, &props), "paramDefine");
  PropertySet p(props);
  p.set_string(kOfxPropLabel, label);
  if (!hint.empty()) p.set_string(kOfxParamPropHint, hint);
  return p;
}

PropertySet ParamDefiner::define_double(const char* name, const std::string& label, double value,
                                        double min, double max, const std::string& hint) const {
  PropertySet p = define(kOfxParamTypeDouble, name, label, hint);
  p.set_double(kOfxParamPropDefault, value);
  p.set_double(kOfxParamPropMin, min);
  p.set_double(kOfxParamPropMax, max);
  p.set_double(kOfxParamPropDisplayMin, min);
  p.set_double(kOfxParamPropDisplayMax, max);
  return p;
}

PropertySet ParamDefiner::define_int(const char* name, const std::string& label, int value, int min,
                                     int max, const std::string& hint) const {
  PropertySet p = define(kOfxParamTypeInteger, name, label, hint);
  p.set_int(kOfxParamPropDefault, value);
  p.set_int(kOfxParamPropMin, min);
  p.set_int(kOfxParamPropMax, max);
  p.set_int(kOfxParamPropDisplayMin, min);
  p.set_int(kOfxParamPropDisplayMax, max);
  return p;
}

PropertySet ParamDefiner::define_bool(const char* name, const std::string& label, bool value,
                                      const std::string& hint) const {
  PropertySet p = define(kOfxParamTypeBoolean, name, label, hint);
  p.set_int(kOfxParamPropDefault, value ? 1 : 0);
  return p;
}

PropertySet ParamDefiner::define_choice(const char* name, const std::string& label,
                                        const std::vector<std::string>& options, int value,
                                        const std::string& hint) const {
  PropertySet p = define(kOfxParamTypeChoice, name, label, hint);
  p.set_strings(kOfxParamPropChoiceOption, options);
  p.set_int(kOfxParamPropDefault, value);
  return p;
}

PropertySet ParamDefiner::define_string(const char* name, const std::string& label,
                                        const std::string& value, const char* mode,
                                        const std::string& hint) const {
  PropertySet p = define(kOfxParamTypeString, name, label, hint);
  p.set_string(kOfxParamPropDefault, value);
  p.set_string(kOfxParamPropStringMode, mode);
  return p;
}

PropertySet ParamDefiner::define_push_button(const char* name, const std::string& label,
                                             const std::string& hint) const {
  return define(kOfxParamTypePushButton, name, label, hint);
}

Param::Param(OfxImageEffectHandle instance, const char* name) : name_(name) {
  OfxParamSetHandle params = nullptr;
  check(image_effect_suite().getParamSet(instance, &params), "getParamSet");
  check(parameter_suite().paramGetHandle(params, name, &handle_, nullptr),
        ("paramGetHandle(" + name_ + ")").c_str());
}

bool Param::set_enabled(bool enabled) const noexcept {
  try {
    OfxPropertySetHandle props = nullptr;
    return parameter_suite().paramGetPropertySet(handle_, &props) == kOfxStatOK &&
           property_suite().propSetInt(props, kOfxParamPropEnabled, 0, enabled ? 1 : 0) ==
               kOfxStatOK;
  } catch (...) {  // a missing suite: StatusError
    return false;
  }
}

double DoubleParam::value(double time) const {
  double v = 0;
  check(parameter_suite().paramGetValueAtTime(handle_, time, &v), "paramGetValueAtTime");
  return v;
}

void DoubleParam::set_value(double value) const {
  check(parameter_suite().paramSetValue(handle_, value), "paramSetValue");
}

int IntParam::value(double time) const {
  int v = 0;
  check(parameter_suite().paramGetValueAtTime(handle_, time, &v), "paramGetValueAtTime");
  return v;
}

void IntParam::set_value(int value) const {
  check(parameter_suite().paramSetValue(handle_, value), "paramSetValue");
}

bool BoolParam::value(double time) const {
  int v = 0;
  check(parameter_suite().paramGetValueAtTime(handle_, time, &v), "paramGetValueAtTime");
  return v != 0;
}

int ChoiceParam::value(double time) const {
  int v = 0;
  check(parameter_suite().paramGetValueAtTime(handle_, time, &v), "paramGetValueAtTime");
  return v;
}

std::string StringParam::value(double time) const {
  const char* v = nullptr;
  check(parameter_suite().paramGetValueAtTime(handle_, time, &v), "paramGetValueAtTime");
  return v ? v : "";
}

}  // namespace mien::ofx
