// Before/after previews of an edited sequence, display-referred (sRGB), for `mien edit`:
// contact sheet PNGs (chosen frames, source above, edit below, each labelled with its frame
// number) and, when ffmpeg is on the PATH, an MP4 with source | edit side by
// side. Both are written to a temporary name and renamed, like every output.
#pragma once

#include <string>
#include <vector>

#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"

namespace mien::cli {

// One column per frame of `frames`, source above and edit below, cropped to `crop` (display
// window pixels; empty: the whole frame).
void write_contact_sheet(const FrameSequence& source, const FrameSequence& edited,
                         const std::vector<int>& frames, const std::string& path, const Rect& crop = {});

// Up to `count` frames evenly across `frames`, ends included.
std::vector<int> spread_frames(const std::vector<int>& frames, size_t count);

// The source and the edit side by side, each at most kMovieSideWidth pixels wide (a larger
// plate is reduced; the face's detail is fastest.png's). False (and nothing written) when
// ffmpeg is not installed.
constexpr int kMovieSideWidth = 1280;
bool write_before_after_movie(const FrameSequence& source, const FrameSequence& edited,
                              const std::vector<int>& frames, const std::string& path, double fps);

}  // namespace mien::cli
