// The OfxHost this program hands to plug-ins: its property set and fetchSuite.
#pragma once

#include <string>
#include <vector>

#include "ofxCore.h"

namespace mien::render {

OfxHost* ofx_host();

// Host emulation (mien-render --emulate no-temporal-access): the host property says this host
// hands plug-ins only the frame they render. Before any plug-in is loaded.
void set_temporal_clip_access(bool offered);

// --emulate depths=LIST: the pixel depths the host property lists (the specification's names,
// kOfxBitDepthByte ...). Images stay float: a plug-in that takes float only should refuse to
// load, as it would in such a host. Before any plug-in is loaded.
void set_supported_pixel_depths(const std::vector<std::string>& depths);

// --emulate no-suite=NAME: fetchSuite answers NULL for suite NAME (every version), as a host
// without it would. Before any plug-in is loaded.
void withhold_suite(const std::string& name);

// The range the timeline suite reports (the graph's frames).
void set_timeline_bounds(double first, double last);
void timeline_bounds(double* first, double* last);

}  // namespace mien::render
