// A stage's options as a node's parameters, made from the stage's description table
// (mien/base/option_table.hpp): declared with the table's default, range, slider and help,
// and read back into the options at a time. No node states an option's range itself.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "mien/base/option_table.hpp"
#include "mien/ofx/params.hpp"

namespace mien::ofx {

// The node's hint for an option: its help, and its unit when it has one.
template <typename Options>
std::string option_hint(const OptionDescription<Options>& d) {
  return std::string(d.help) + (*d.unit ? std::string(" (") + d.unit + ")" : "");
}

// Declares one parameter per option of `table`, in its order.
template <typename Options>
void define_option_params(const ParamDefiner& params, const OptionTable<Options>& table) {
  for (const auto& d : table) {
    const double value = d.default_value();
    switch (d.kind) {
      case OptionKind::real: {
        const PropertySet p =
            params.define_double(d.name, d.label, value, d.low, d.high, option_hint(d));
        p.set_double(kOfxParamPropDisplayMin, d.display_low);
        p.set_double(kOfxParamPropDisplayMax, d.display_high);
        break;
      }
      case OptionKind::integer:
        params.define_int(d.name, d.label, static_cast<int>(value), static_cast<int>(d.low),
                          static_cast<int>(d.high), option_hint(d));
        break;
      case OptionKind::choice:
        params.define_choice(d.name, d.label, d.choices, static_cast<int>(value), option_hint(d));
        break;
    }
  }
}

// The parameters of `table`'s options on an instance, fetched once (in its constructor).
template <typename Options>
class OptionParams {
 public:
  OptionParams(OfxImageEffectHandle instance, const OptionTable<Options>& table) : table_(table) {
    for (const auto& d : table) {
      switch (d.kind) {
        case OptionKind::real:
          params_.emplace_back(DoubleParam(instance, d.name));
          break;
        case OptionKind::integer:
          params_.emplace_back(IntParam(instance, d.name));
          break;
        case OptionKind::choice:
          params_.emplace_back(ChoiceParam(instance, d.name));
          break;
      }
    }
  }

  // `options` with every option of the table set to its parameter's value at `time`. A value
  // outside the table's range (a host that does not clamp, a project file edited by hand) is
  // mien::Error naming the parameter.
  Options value(double time, Options options = {}) const {
    for (size_t i = 0; i < table_.size(); ++i) {
      const auto& d = table_[i];
      const double v = std::visit(
          [time](const auto& param) { return static_cast<double>(param.value(time)); }, params_[i]);
      if (!(v >= d.low && v <= d.high))
        throw Error({{}, std::nullopt, d.name}, format_option_number(v) + " is outside " +
                                                    format_option_number(d.low) + "-" +
                                                    format_option_number(d.high));
      d.set(options, v);
    }
    return options;
  }

 private:
  const OptionTable<Options>& table_;
  std::vector<std::variant<DoubleParam, IntParam, ChoiceParam>> params_;
};

}  // namespace mien::ofx
