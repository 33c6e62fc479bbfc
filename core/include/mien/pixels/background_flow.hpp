// Background flow (§4, "correcting boundary compatibility"): dense optical flow from frame t
// to source frame j, so that the area around the face, taken from I_j, lines up with frame
// t. OpenCV's DIS (Kroeger et al., "Fast Optical Flow using Dense Inverse Search", ECCV 2016)
// on a luma image of the two frames.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mien/image/image_view.hpp"

namespace mien {

// DIS's own presets. Default medium: the background flow matters where the face is copied
// from another frame, and there accuracy is worth more than the few milliseconds fast
// saves; the flow is computed only over the head's work region, so medium stays cheap at
// 1080p (docs/blend.md has the measurements).
enum class DisPreset { ultrafast, fast, medium };
const char* dis_preset_name(DisPreset preset);
DisPreset parse_dis_preset(const std::string& name);  // throws mien::Error on another name

// A 2-channel displacement field over a rectangle, row-major (dx, dy) per pixel.
struct FlowField {
  Rect bounds;
  std::vector<Eigen::Vector2f> displacement;
  Eigen::Vector2f at(int x, int y) const {
    return displacement[static_cast<size_t>(y - bounds.y) * bounds.width + (x - bounds.x)];
  }
};

// The backward flow over `region`: pixel p of frame t looks like pixel p + flow(p) of I_j.
// Both views must cover `region`. Colours are reduced to display-referred luma (sRGB curve
// of Rec. 709 luma, 8 bits, as DIS expects); non-finite values count as black. A region
// wider or taller than 640 px is matched reduced by a whole factor (area filter) and the
// flow brought back bilinearly: the surroundings of a face move smoothly, and at 1080p this
// quarters DIS's cost.
FlowField background_flow(const ConstImageView& frame_t, const ConstImageView& frame_j,
                          const Rect& region, DisPreset preset);

}  // namespace mien
