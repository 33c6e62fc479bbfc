#include "mien/ofx/analyse.hpp"

#include <cmath>

#include "mien/ofx/progress.hpp"

namespace mien::ofx {

PropertySet define_analyse_button(const ParamDefiner& params, const char* name,
                                  const std::string& label, const std::string& hint) {
  return params.define_push_button(name, label, hint);
}

bool pressed(const std::string& changed, const std::string& reason, const char* button) {
  return changed == button && reason == kOfxChangeUserEdited;
}

AnalyseResult analyse_clip(OfxImageEffectHandle instance, const Clip& clip, const std::string& label,
                           const std::function<void(double, const Image&)>& step,
                           const std::optional<OfxRangeD>& only) {
  AnalyseResult result;
  const OfxRangeD range = only ? *only : clip.frame_range();
  const double first = std::ceil(range.min);
  const double last = std::floor(range.max);
  const double count = last - first + 1;
  Progress progress(instance, label);
  for (double time = first; time <= last; time += 1) {
    if (!progress.update((time - first) / count)) {
      result.cancelled = true;
      return result;
    }
    const Image image = clip.fetch(time);
    if (!image) {
      ++result.missing;
      continue;
    }
    step(time, image);
    ++result.frames;
  }
  progress.update(1.0);
  return result;
}

}  // namespace mien::ofx
