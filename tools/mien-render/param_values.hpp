// Parameter values from a graph file: numbers, arrays of numbers, booleans, strings,
// choice options by label or index, and {"keys": [[frame, value], ...]} for animation.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "host_objects.hpp"

namespace mien::render {

// Throws mien::Error naming `label` and the parameter for an unknown name or a value that
// does not fit the parameter's type.
void apply_params(Effect& instance, const nlohmann::json& params, const std::string& label);

}  // namespace mien::render
