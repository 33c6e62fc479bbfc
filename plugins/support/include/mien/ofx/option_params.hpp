// A stage's options as a node's parameters, made from the stage's description table
// (mien/base/option_table.hpp): declared with the table's default, range, slider and help,
// and read back into the options at a time. No node states an option's range itself.
// Options the table does not offer in a node keep the value the caller starts from.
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
    if (!d.in_node()) continue;
    const double value = d.default_value();
    switch (d.kind) {
      case OptionKind::real: {
        const PropertySet p =
            params.define_double(d.param_name(), d.label, value, d.low, d.high, option_hint(d));
        p.set_double(kOfxParamPropDisplayMin, d.display_low);
        p.set_double(kOfxParamPropDisplayMax, d.display_high);
        break;
      }
      case OptionKind::integer:
        params.define_int(d.param_name(), d.label, static_cast<int>(value), static_cast<int>(d.low),
                          static_cast<int>(d.high), option_hint(d));
        break;
      case OptionKind::choice:
        params.define_choice(d.param_name(), d.label, d.choices, static_cast<int>(value),
                             option_hint(d));
        break;
    }
  }
}

// The parameters of `table`'s options on an instance, fetched once (in its constructor).
template <typename Options>
class OptionParams {
 public:
  OptionParams(OfxImageEffectHandle instance, const OptionTable<Options>& table) {
    for (const auto& d : table) {
      if (!d.in_node()) continue;
      switch (d.kind) {
        case OptionKind::real:
          params_.push_back({&d, DoubleParam(instance, d.param_name())});
          break;
        case OptionKind::integer:
          params_.push_back({&d, IntParam(instance, d.param_name())});
          break;
        case OptionKind::choice:
          params_.push_back({&d, ChoiceParam(instance, d.param_name())});
          break;
      }
    }
  }

  // `options` with every option of the table set to its parameter's value at `time`. A value
  // outside the table's range (a host that does not clamp, a project file edited by hand) is
  // mien::Error naming the parameter.
  Options value(double time, Options options = {}) const {
    for (const auto& [d, param] : params_) {
      const double v =
          std::visit([time](const auto& p) { return static_cast<double>(p.value(time)); }, param);
      if (!(v >= d->low && v <= d->high))
        throw Error({{}, std::nullopt, d->param_name()}, format_option_number(v) + " is outside " +
                                                             format_option_number(d->low) + "-" +
                                                             format_option_number(d->high));
      d->set(options, v);
    }
    return options;
  }

 private:
  struct Bound {
    const OptionDescription<Options>* description;  // in the table, which outlives the node
    std::variant<DoubleParam, IntParam, ChoiceParam> param;
  };
  std::vector<Bound> params_;
};

}  // namespace mien::ofx
