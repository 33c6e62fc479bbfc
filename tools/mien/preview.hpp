// Before/after previews of an edited sequence, display-referred (sRGB), for `mien edit`:
// a contact sheet PNG (six frames over the range, source above, edit below, each labelled
// with its frame number) and, when ffmpeg is on the PATH, an MP4 with source | edit side by
// side. Both are written to a temporary name and renamed, like every output.
#pragma once

#include <string>
#include <vector>

#include "mien/frame_sequence.hpp"

namespace mien::cli {

void write_contact_sheet(const FrameSequence& source, const FrameSequence& edited,
                         const std::vector<int>& frames, const std::string& path);

// False (and nothing written) when ffmpeg is not installed.
bool write_before_after_movie(const FrameSequence& source, const FrameSequence& edited,
                              const std::vector<int>& frames, const std::string& path, double fps);

}  // namespace mien::cli
