// How a front end runs the rows of one frame's render: in bands at once on several threads
// (an OFX host's multithread suite, a pool of the command line's), or in one call. The stages
// make everything a frame shares (a mesh, a plan) before they split, and their pixels never
// depend on the split, so any RowBands gives the same frame.
#pragma once

#include <functional>

namespace mien {

// Calls `rows(y0, y1)` for bands [y0, y1) that cover [first, end) once, and returns when all
// have returned; rethrows an exception of any band on the calling thread.
using RowBands =
    std::function<void(int first, int end, const std::function<void(int y0, int y1)>& rows)>;

// `bands`, or one band on the calling thread when it is empty.
inline void run_in_row_bands(const RowBands& bands, int first, int end,
                             const std::function<void(int y0, int y1)>& rows) {
  if (end <= first) return;
  if (bands) {
    bands(first, end, rows);
  } else {
    rows(first, end);
  }
}

}  // namespace mien
