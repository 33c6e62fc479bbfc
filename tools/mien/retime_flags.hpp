// The retime's options and the edit as `mien retime` and `mien edit` read them from their flags:
// the described options (retime_option_table()), the limits in frames where the command takes them
// (--band N, --max-step N, --max-hold N: each limit in seconds or in frames, not both) and
// --fps; a paper-only limit with the smooth method is refused, naming the flag. Read before any
// file is, so that a bad flag stops a command before it starts.
#pragma once

#include "arguments.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime.hpp"

namespace mien::cli {

RetimeOptions read_retime_flags(const Arguments& a);

// The magnitude edit --alpha A and its companions describe (--frames F-L, --components a+b,
// --neutral shot|model, --neutral-frame N, --ease N where the command takes it): the fields an
// edit file holds.
EditSpec read_edit_flags(const Arguments& a);

}  // namespace mien::cli
