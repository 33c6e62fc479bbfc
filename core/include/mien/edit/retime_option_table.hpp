// The retime's options described once (mien/base/option_table.hpp): `mien retime`'s flags and
// help, the Retime DTW node's parameters and RetimeOptions::validate() come from this table.
// Not in it: the limits in frames (`mien retime --band N`, `--max-step N`, `--max-hold N`),
// the command line's alternative to a duration, and the frame rate (`--fps`; the node takes
// the host's); the retime sidecar records the limits as the retime ran with them, in frames
// (edit.dtw, edit.retime), so that a rerun is exact.
#pragma once

#include "mien/base/option_table.hpp"
#include "mien/edit/retime.hpp"

namespace mien {

const OptionTable<RetimeOptions>& retime_option_table();

// The options only the smooth method reads, and those only the paper's DTW reads: a node
// disables the other method's, the command line refuses them with the other method.
bool read_by_smooth_retime_only(const OptionDescription<RetimeOptions>& option);
bool read_by_paper_retime_only(const OptionDescription<RetimeOptions>& option);

}  // namespace mien
