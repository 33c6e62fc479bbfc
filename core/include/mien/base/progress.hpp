// One interface through which every long stage says how far it is and learns that it should
// stop: the track (frames), the fit and its smoothing search (iterations), the clip import
// (frames). The command line draws it as a progress bar, a node hands it to the host's
// progress suite, whose cancel button answers false.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>

namespace mien {

struct ProgressStep {
  int done = 0;                  // steps done: frames tracked, iterations of the fit, ...
  int total = 0;                 // steps in all (for a fit, its cap: it may stop sooner)
  std::optional<double> energy;  // what an optimisation minimises, after this step

  // done / total in [0, 1]; 0 when the total is unknown.
  double fraction() const { return total > 0 ? std::clamp(double(done) / total, 0.0, 1.0) : 0.0; }
};

// Called after every step. Returning false cancels: the stage stops after this step with what
// it has, as each stage states. An empty function reports to no one and never cancels.
using Progress = std::function<bool(const ProgressStep& step)>;

}  // namespace mien
