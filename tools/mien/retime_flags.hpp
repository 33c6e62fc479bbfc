// The retime's options as `mien retime` and `mien edit` read them from their flags: the
// described options (retime_option_table()), the limits in frames where the command takes them
// (--band N, --max-step N, --max-hold N: each limit in seconds or in frames, not both) and
// --fps; a paper-only limit with the smooth method is refused, naming the flag. Read before any
// file is, so that a bad flag stops a command before it starts.
#pragma once

#include "arguments.hpp"
#include "mien/edit/retime.hpp"

namespace mien::cli {

RetimeOptions read_retime_flags(const Arguments& a);

}  // namespace mien::cli
