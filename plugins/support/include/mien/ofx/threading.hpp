// Rows of a render window split over the host's threads (multithread suite), or run on
// the calling thread when the host has no such suite. An exception in any band is
// rethrown on the calling thread once every band has returned.
#pragma once

#include <functional>

#include "mien/base/row_bands.hpp"
#include "ofxCore.h"

namespace mien::ofx {

// rows(y1, y2) for bands [y1, y2) covering window.y1 .. window.y2.
void parallel_rows(const OfxRectI& window, const std::function<void(int y1, int y2)>& rows);

// The same as core's RowBands: how a node hands a stage the host's threads for one frame.
mien::RowBands host_row_bands();

}  // namespace mien::ofx
