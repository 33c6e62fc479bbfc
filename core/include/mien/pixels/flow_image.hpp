// The flow image that passes from Expression Flow to Boundary Blend (and to a compositor's
// own STMap / IDistort-style warp): per pixel R, G = backward displacement in pixels of the
// full-resolution frame (output pixel p samples the source frame at p + (R, G)), B = 0,
// A = face matte; float32 EXR over the frame's display window. Under an OFX render scale s
// the images are s times smaller, so a node scales R and G by s (docs/formats.md).
//
// Provenance rides in string attributes, so that the blend can refuse a flow made from
// another retime sidecar or for another frame:
//   mien:schema "mien.flow/1", mien:retime_checksum (CRC-32 of the retime sidecar's bytes),
//   mien:frame t, mien:source_frame s(t) (a frame number, or a position between two such as
//   "2390.25"), mien:leaves_alone "1" when the edit leaves t as it is.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "mien/image/image.hpp"
#include "mien/sidecar/fit_sidecar.hpp"

namespace mien {

// A zero flow image (R, G, B, A float32) over the display window of `frame`.
Image make_flow_image(const ImageHeader& frame);

// The largest displacement |(R, G)| in pixels where the matte is above 0; 0 without a face.
double largest_face_displacement(const Image& flow);

std::map<std::string, std::string> flow_provenance(uint32_t retime_checksum, int frame,
                                                   double source_position, bool leaves_alone);

struct FlowProvenance {
  uint32_t retime_checksum = 0;
  int frame = 0;
  double source_position = 0;
  bool leaves_alone = false;
};
// Throws mien::Error naming `path` when the attributes are missing or malformed (not a
// flow image of ours).
FlowProvenance read_flow_provenance(const std::map<std::string, std::string>& attributes,
                                    const std::string& path);

// Refuses a frame whose display window is not the fit's image size (naming file and frame).
void check_frame_matches_fit(const ImageHeader& frame, const FitSidecar& fit,
                             const std::string& path, int frame_number);

}  // namespace mien
