// The OfxHost this program hands to plug-ins: its property set and fetchSuite.
#pragma once

#include "ofxCore.h"

namespace mien::render {

OfxHost* ofx_host();

// The range the timeline suite reports (the graph's frames).
void set_timeline_bounds(double first, double last);
void timeline_bounds(double* first, double* last);

}  // namespace mien::render
