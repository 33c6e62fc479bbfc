// The five nodes, one folder each, each described by one function; mien_bundle.cpp lists them
// in the one bundle they ship in.
#pragma once

#include "mien/ofx/effect.hpp"

namespace mien::ofx {

PluginDefinition track_landmarks_definition();  // org.mien.TrackLandmarks
PluginDefinition fit_face_definition();         // org.mien.FitFace
PluginDefinition retime_dtw_definition();       // org.mien.RetimeDTW
PluginDefinition expression_flow_definition();  // org.mien.ExpressionFlow
PluginDefinition boundary_blend_definition();   // org.mien.BoundaryBlend

}  // namespace mien::ofx
