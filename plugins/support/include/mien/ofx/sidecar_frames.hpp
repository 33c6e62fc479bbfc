// Host time and the sidecars' frame numbers. The sidecars number frames as the files do
// (2376…); a host may number them otherwise: MLT's melt counts from 0 at the filter's
// position. Every node that reads a sidecar has a "Frame offset" parameter, and
// sidecar frame = host time + offset.
//
// A frame the host asks for that the sidecar lacks renders as the node does outside its
// sidecar (Source as it is). When no frame of the host's clip is in the sidecar (a numbering
// fault, not a shot tracked in part) the node warns, naming the frame, the sidecar's range
// and, when the host's clip starts at 0 and the sidecar does not, the offset that fits.
#pragma once

#include <string>

#include "mien/ofx/clip.hpp"
#include "mien/ofx/params.hpp"

namespace mien::ofx {

constexpr const char* kFrameOffsetParam = "frame_offset";

void define_frame_offset_param(const ParamDefiner& params);

class FrameOffsetParam {
 public:
  explicit FrameOffsetParam(OfxImageEffectHandle instance) : param_(instance, kFrameOffsetParam) {}
  // The sidecar frame host time `time` shows.
  int sidecar_frame(double time) const;
  // The host time of sidecar position `position` (a retime's source position).
  double host_time(double position, double time) const { return position - param_.value(time); }

 private:
  IntParam param_;
};

// The warning for sidecar frame `frame` missing from `sidecar` (frames `first`-`last`).
void warn_frame_not_in_sidecar(OfxImageEffectHandle effect, const Clip& source, double time,
                               int frame, int first, int last, const std::string& sidecar);

}  // namespace mien::ofx
