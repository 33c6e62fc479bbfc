// `mien fit --plot energies.png`: the paper's Fig. 3 for a fit — the expression trajectory
// reduced to 3D by PCA (left) and the energies after every step (right, log scale).
#pragma once

#include <string>

#include "mien/fit/fit.hpp"

namespace mien::cli {

void write_fit_plot(const std::string& path, const FitResult& result);

}  // namespace mien::cli
