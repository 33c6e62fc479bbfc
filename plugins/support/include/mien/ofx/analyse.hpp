// The "Analyse" push button of nodes that measure a whole clip before rendering it (a
// tracker, a fit): in the instance-changed action of the button, where the specification
// allows image fetches when the user pressed it, `step` runs over every frame of the clip's
// frame range with a progress bar, and stops when the user cancels.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "mien/ofx/clip.hpp"
#include "mien/ofx/params.hpp"

namespace mien::ofx {

// Declares the button.
PropertySet define_analyse_button(const ParamDefiner& params, const char* name,
                                  const std::string& label, const std::string& hint = "");

// True when a changed_param() call is the user pressing button `button`.
bool pressed(const std::string& changed, const std::string& reason, const char* button);

struct AnalyseResult {
  int frames = 0;       // frames given to `step`
  int missing = 0;      // frames of the range the host had no image for
  bool cancelled = false;
};

// step(time, image) for each whole frame of `range` (default: clip.frame_range()), in order.
AnalyseResult analyse_clip(OfxImageEffectHandle instance, const Clip& clip, const std::string& label,
                           const std::function<void(double time, const Image& image)>& step,
                           const std::optional<OfxRangeD>& range = std::nullopt);

}  // namespace mien::ofx
