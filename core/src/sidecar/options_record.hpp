// A stage's options as its sidecar records them, written and read from the stage's
// description table (mien/base/option_table.hpp), so that every option is recorded and a
// sidecar replays what it was made with. A name with a dot nests: "weights.brows" is
// {"weights": {"brows": ...}}. Reals are JSON numbers with a fraction, integers without one,
// choices their names.
// Private to core/: the stages that write sidecars share it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "base/json_fields.hpp"
#include "mien/base/option_table.hpp"

namespace mien {

// The JSON value holding `name` ("a.b": the member "b" of the object "a"), created on the way.
inline nlohmann::json& option_record_slot(nlohmann::json& record, const std::string& name) {
  nlohmann::json* at = &record;
  for (size_t start = 0;;) {
    const size_t dot = name.find('.', start);
    at = &(*at)[name.substr(start, dot - start)];
    if (dot == std::string::npos) return *at;
    start = dot + 1;
  }
}

// nullptr when `record` does not hold `name`; an enclosing member that is not an object
// ("weights": 3) is mien::Error naming it.
inline const nlohmann::json* find_option_record(const nlohmann::json& record,
                                                const std::string& name,
                                                const json_fields::Fields& fields) {
  const nlohmann::json* at = &record;
  for (size_t start = 0;;) {
    const size_t dot = name.find('.', start);
    if (!at->is_object())
      fields.fail(start == 0 ? std::string("options") : "options." + name.substr(0, start - 1),
                  "expected an object");
    const auto found = at->find(name.substr(start, dot - start));
    if (found == at->end()) return nullptr;
    at = &*found;
    if (dot == std::string::npos) return at;
    start = dot + 1;
  }
}

template <typename Options>
nlohmann::json options_record(const OptionTable<Options>& table, const Options& options) {
  nlohmann::json record = nlohmann::json::object();
  for (const OptionDescription<Options>& d : table) {
    const double value = d.get(options);
    nlohmann::json& slot = option_record_slot(record, d.name);
    switch (d.kind) {
      case OptionKind::real:
        slot = value;
        break;
      case OptionKind::integer:
        slot = static_cast<int>(value);
        break;
      case OptionKind::choice:
        slot = option_value_text(d, value);
        break;
    }
  }
  return record;
}

// `defaults` with every option `record` holds read into it; an option it lacks (a sidecar
// written before the option was recorded) keeps its default. A value of the wrong type, a
// name that is not a choice, or one outside the option's range is mien::Error naming
// "options.NAME" of the file `fields` reads.
template <typename Options>
Options options_from_record(const OptionTable<Options>& table, const nlohmann::json& record,
                            const json_fields::Fields& fields, Options defaults) {
  for (const OptionDescription<Options>& d : table) {
    const nlohmann::json* value = find_option_record(record, d.name, fields);
    if (!value) continue;
    const std::string path = std::string("options.") + d.name;
    double number = 0;
    if (d.kind == OptionKind::choice) {
      if (!value->is_string())
        fields.fail(path, "expected a string, found " + std::string(value->type_name()));
      const std::string name = value->get<std::string>();
      number = -1;
      for (size_t i = 0; i < d.choices.size(); ++i)
        if (d.choices[i] == name) number = static_cast<double>(i);
      if (number < 0) fields.fail(path, "'" + name + "' is not one of the choices");
    } else {
      number = d.kind == OptionKind::integer ? fields.integer(*value, path)
                                             : fields.number(*value, path);
      if (number < d.low || number > d.high)
        fields.fail(path, format_option_number(number) + " is outside " +
                              format_option_number(d.low) + "-" + format_option_number(d.high));
    }
    d.set(defaults, number);
  }
  return defaults;
}

}  // namespace mien
