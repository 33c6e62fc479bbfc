// The fit's options described once (mien/base/option_table.hpp): `mien fit`'s flags and help,
// the Fit Face node's parameters, FitOptions::validate() and the fit sidecar's "options"
// record all come from this table. The temporal λ's can also be chosen by the smoothing
// search (mien/fit/smoothing.hpp), which is the stage's choice, not one of these options.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mien/base/option_table.hpp"
#include "mien/fit/fit.hpp"
#include "mien/sidecar/fit_sidecar.hpp"

namespace mien {

const OptionTable<FitOptions>& fit_option_table();

// Every option as the fit sidecar's "options" records it (to_sidecar writes it).
nlohmann::json fit_options_record(const FitOptions& options);

// The options the fit in `fit` ran with, read from its "options" record: a sidecar replays
// its fit with them. An option the record lacks (a sidecar older than the option's record)
// keeps the default of the recorded method. Errors name `fit_path` and "options.NAME".
FitOptions recorded_fit_options(const FitSidecar& fit, const std::string& fit_path);

}  // namespace mien
