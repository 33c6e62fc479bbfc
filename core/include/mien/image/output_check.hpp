// Refusing an output that is one of the command's own inputs: writing it would destroy the
// input (a fit written over its landmarks, overlays written over the footage). Files are
// compared by identity, device and inode after following links, so another spelling of
// the same path, a symbolic link or a hard link to an input is caught too.
#pragma once

#include <string>
#include <vector>

#include "mien/image/frame_sequence.hpp"

namespace mien {

// The paths of `frames` of a sequence: what a command reads or writes of a pattern.
std::vector<std::string> sequence_paths(const FrameSequence& sequence,
                                        const std::vector<int>& frames);

// Checks every output path (resolve_output_path: its kind and folder) and throws
// mien::Error naming the output when it is the same file as one of `inputs`, or as another
// output. Inputs that do not exist are skipped: their reader reports them.
void check_outputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

}  // namespace mien
