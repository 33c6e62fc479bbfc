// The OfxHost this program hands to plug-ins: its property set and fetchSuite.
#pragma once

#include "ofxCore.h"

namespace mien::render {

OfxHost* ofx_host();

// Host emulation (mien-render --emulate no-temporal-access): the host property says this host
// hands plug-ins only the frame they render. Before any plug-in is loaded.
void set_temporal_clip_access(bool offered);

// The range the timeline suite reports (the graph's frames).
void set_timeline_bounds(double first, double last);
void timeline_bounds(double* first, double* last);

}  // namespace mien::render
