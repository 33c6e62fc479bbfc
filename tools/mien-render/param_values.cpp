#include "param_values.hpp"

#include <vector>

#include "mien/base/error.hpp"

namespace mien::render {

namespace {

[[noreturn]] void fail(const std::string& label, const std::string& param, const std::string& what) {
  throw Error({}, label + ": parameter '" + param + "': " + what);
}

std::vector<double> numbers(const Param& param, const nlohmann::json& value,
                            const std::string& label) {
  const int n = param.dimension();
  std::vector<double> result;
  if (param.type() == kOfxParamTypeBoolean && value.is_boolean()) return {value.get<bool>() ? 1.0 : 0.0};
  if (param.type() == kOfxParamTypeChoice && value.is_string()) {
    const auto options = param.props().get_strings(kOfxParamPropChoiceOption);
    for (size_t i = 0; i < options.size(); ++i)
      if (options[i] == value.get<std::string>()) return {static_cast<double>(i)};
    std::string list;
    for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
    fail(label, param.name(), "no option '" + value.get<std::string>() + "' (options: " + list + ")");
  }
  if (n == 1 && value.is_number()) return {value.get<double>()};
  if (value.is_array() && static_cast<int>(value.size()) == n) {
    for (const auto& v : value) {
      if (!v.is_number()) break;
      result.push_back(v.get<double>());
    }
    if (static_cast<int>(result.size()) == n) return result;
  }
  fail(label, param.name(),
       "expects " + (n == 1 ? std::string("a number") : std::to_string(n) + " numbers") +
           " for type " + param.type() + ", got " + value.dump());
}

}  // namespace

void apply_params(Effect& instance, const nlohmann::json& params, const std::string& label) {
  for (const auto& [name, value] : params.items()) {
    Param* param = instance.params().find(name);
    if (!param) {
      std::string list;
      for (const auto& p : instance.params().params())
        if (p->dimension() > 0 || p->is_text()) list += (list.empty() ? "" : ", ") + p->name();
      fail(label, name, "the plug-in has no such parameter (its parameters: " +
                            (list.empty() ? std::string("none") : list) + ")");
    }
    if (param->is_text()) {
      if (!value.is_string()) fail(label, name, "expects a string");
      param->set_text(value.get<std::string>());
      continue;
    }
    if (param->dimension() == 0) fail(label, name, "a " + param->type() + " holds no value");
    if (value.is_object()) {
      if (value.size() != 1 || !value.contains("keys") || !value.at("keys").is_array() ||
          value.at("keys").empty())
        fail(label, name, "an animated value is {\"keys\": [[frame, value], ...]}");
      if (param->type() == kOfxParamTypeBoolean || param->type() == kOfxParamTypeChoice)
        fail(label, name, "booleans and choices do not animate on this host");
      std::map<double, std::vector<double>> keys;
      for (const auto& key : value.at("keys")) {
        if (!key.is_array() || key.size() != 2 || !key[0].is_number())
          fail(label, name, "each key is [frame, value]");
        keys[key[0].get<double>()] = numbers(*param, key[1], label);
      }
      param->set_keys(keys);
      param->props().set_int(kOfxParamPropIsAnimating, {1});
      continue;
    }
    param->set_value(numbers(*param, value, label));
  }
}

}  // namespace mien::render
