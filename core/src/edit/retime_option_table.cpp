#include "mien/edit/retime_option_table.hpp"

#include <cstring>

namespace mien {
namespace {

OptionTable<RetimeOptions> make_table() {
  using O = RetimeOptions;
  // In seconds, at the fit's frame rate or else the host's (docs/retime.md): 2 s, 0.24 s and
  // 0.48 s are 50, 6 and 12 frames (max_hold 11) at 25 fps.
  return {
      real_option<O>("band_seconds", "band-seconds", "DTW band (s)", "s",
                     "how far from t the map may draw; 0: the identity map", &O::seconds,
                     &RetimeLimitsInSeconds::band, 0, 1e5, 0, 10),
      real_option<O>("max_jump_seconds", "max-jump-seconds", "Largest jump (s)", "s",
                     "paper: the map's largest forward step (at least one frame)", &O::seconds,
                     &RetimeLimitsInSeconds::max_jump, 1e-6, 1e5, 0.04, 2),
      real_option<O>("max_hold_seconds", "max-hold-seconds", "Longest hold (s)", "s",
                     "paper: the longest one source frame shows", &O::seconds,
                     &RetimeLimitsInSeconds::max_hold, 0, 1e5, 0, 2),
      choice_option<O>("retime_method", "retime", "Retime",
                       "smooth: frame t is its own source wherever the expression flow reaches "
                       "the target, elsewhere a smooth motion through the shot (interpolated "
                       "between frames); paper: the paper's DTW, whole frames with holds and "
                       "jumps",
                       &O::method, {RetimeMethod::smooth, RetimeMethod::paper}, retime_method_name),
      real_option<O>("min_speed", "min-speed", "Slowest speed", "source frames per frame",
                     "smooth: the slowest the source plays (above 0: never freezes)", &O::speed,
                     &RetimeSpeedLimits::min_speed, 0, 1, 0, 1),
      real_option<O>("max_speed", "max-speed", "Fastest speed", "source frames per frame",
                     "smooth: the fastest the source plays", &O::speed,
                     &RetimeSpeedLimits::max_speed, 1, 100, 1, 10),
      real_option<O>("max_acceleration", "max-acceleration", "Acceleration (/s)", "per second",
                     "smooth: how fast the speed may change", &O::speed,
                     &RetimeSpeedLimits::max_acceleration, 1e-6, 1e5, 0.5, 50),
      real_option<O>("speed_cost", "speed-cost", "Pace cost", "",
                     "smooth: the cost per frame of playing at speed 0 or 2, against the face's "
                     "distance",
                     &O::speed, &RetimeSpeedLimits::speed_cost, 0, 1e6, 0, 5),
      real_option<O>("reach_cm", "reach-cm", "Flow reach (cm)", "cm",
                     "smooth: frame t is its own source where the flow's residual stays within "
                     "this on the face",
                     &O::reach, &FlowReachOptions::max_residual_cm, 0, 100, 0, 5),
      real_option<O>("opening_tolerance_cm", "opening-tolerance-cm", "Opening tolerance (cm)", "cm",
                     "smooth: and the mouth opens no wider than frame t's by more than this",
                     &O::reach, &FlowReachOptions::opening_tolerance_cm, 0, 100, 0, 1),
      real_option<O>("eye_opening_tolerance_cm", "eye-opening-tolerance-cm",
                     "Eye opening tolerance (cm)", "cm",
                     "smooth: and no eye opens wider than frame t's by more than this", &O::reach,
                     &FlowReachOptions::eye_opening_tolerance_cm, 0, 100, 0, 1),
      real_option<O>("bias", "bias", "Nearness bias", "", "cost of a whole band away from t (§5.4)",
                     &O::bias, 0, 1e6, 0, 10),
      real_option<O>("component_weight", "component-weight", "Component weight", "",
                     "with named expressions: how much more their part of the distance counts",
                     &O::component_weight, 0, 1e6, 0, 100),
  };
}

bool named_one_of(const OptionDescription<RetimeOptions>& option,
                  std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (std::strcmp(option.name, name) == 0) return true;
  return false;
}

}  // namespace

const OptionTable<RetimeOptions>& retime_option_table() {
  static const OptionTable<RetimeOptions> table = make_table();
  return table;
}

bool read_by_smooth_retime_only(const OptionDescription<RetimeOptions>& option) {
  return named_one_of(option, {"min_speed", "max_speed", "max_acceleration", "speed_cost",
                               "reach_cm", "opening_tolerance_cm", "eye_opening_tolerance_cm"});
}

bool read_by_paper_retime_only(const OptionDescription<RetimeOptions>& option) {
  return named_one_of(option, {"max_jump_seconds", "max_hold_seconds"});
}

}  // namespace mien
