#include "mien/ofx/sidecar_frames.hpp"

#include <cmath>

#include "mien/ofx/messages.hpp"

namespace mien::ofx {

void define_frame_offset_param(const ParamDefiner& params) {
  constexpr int kLimit = 2'000'000'000;
  params.define_int(kFrameOffsetParam, "Frame offset", 0, -kLimit, kLimit,
                    "added to the host's frame number to find the frame in the sidecars (which "
                    "number frames as the files do); e.g. 2376 in a host that counts the clip "
                    "from 0");
}

int FrameOffsetParam::sidecar_frame(double time) const {
  return static_cast<int>(std::lround(time)) + param_.value(time);
}

void warn_frame_not_in_sidecar(OfxImageEffectHandle effect, const Clip& source, double time,
                               int frame, int first, int last, const std::string& sidecar) {
  const int host_frame = static_cast<int>(std::lround(time));
  const int offset = frame - host_frame;
  const OfxRangeD clip = source.frame_range();
  // A clip that shares frames with the sidecar is a shot tracked in part: its other frames
  // are Source by design, not a numbering fault, and say nothing.
  if (clip.max + offset >= first && clip.min + offset <= last) return;
  std::string text = "Frame " + std::to_string(frame);
  if (frame != host_frame)
    text += " (host frame " + std::to_string(host_frame) + " + Frame offset)";
  text += " is not in " + sidecar + " (frames " + std::to_string(first) + "-" +
          std::to_string(last) + "): Source is shown as it is.";
  if (clip.min == 0 && first != 0 && frame == host_frame)
    text += " The host numbers this clip from 0: set Frame offset to " + std::to_string(first) +
            " if the clip starts at the sidecar's first frame.";
  set_persistent_message(effect, kOfxMessageWarning, text);
}

}  // namespace mien::ofx
