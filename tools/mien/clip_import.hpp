// A video clip (mp4, mov, webm, anything ffmpeg reads) as an EXR frame sequence, with the
// colour handling of scripts/fetch-data.sh: ffmpeg turns YCbCr into full-range 8-bit (or
// 16-bit, for deeper sources) R'G'B' with the stream's matrix and range; OpenImageIO's
// sRGB -> linear conversion (the one oiiotool --colorconvert sRGB linear runs) removes the
// transfer curve; primaries stay as they are (Rec.709/sRGB); alpha 1; half float, ZIP. The
// clip's sample aspect ratio becomes the frames' PixelAspectRatio, its average frame rate
// their framesPerSecond (what `mien track` carries into the track).
//
// ffmpeg and ffprobe are run as programs from PATH (never through a shell).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "mien/base/progress.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"

namespace mien {

struct ClipInfo {
  int width = 0, height = 0;
  int frame_count = 0;      // decoded pictures (video packets, as ffprobe counts them)
  double frame_rate = 0;    // frames per second (average)
  // The same as ffprobe's ratio (30000/1001), which the frames' framesPerSecond states;
  // absent when the stream has no average rate ("0/0").
  std::optional<FrameRateRatio> frames_per_second;
  double pixel_aspect = 1;  // sample aspect ratio; 1 when the stream states none
  std::string codec;
  // YCbCr -> R'G'B' as ffmpeg's scale filter names them. The rule: the stream's tags when
  // it has them; untagged, BT.709 from 720 lines up, else BT.601, and limited ("tv") range.
  std::string matrix;  // "bt601", "bt709" or "bt2020"
  std::string range;   // "tv" (limited) or "pc" (full)
  bool matrix_tagged = false, range_tagged = false;
  int bits = 8;  // per sample of the decoded pictures: 8, or 16 for deeper sources
};

// ffprobe's account of the clip's first video stream. Throws mien::Error naming the clip
// when ffprobe is missing, cannot read it, or it holds no video.
ClipInfo probe_clip(const std::string& clip);

// Decodes pictures first..last (1-based, in decoding order: frame n is the n-th picture) and
// writes picture n to out.path(n), each atomically. Throws mien::Error naming the clip and
// frame when the range is outside the clip, ffmpeg is missing or fails, or a frame cannot be
// written; frames already written stay (each is whole). `progress` counts frames; cancelled,
// the conversion stops after the frame written.
void convert_clip(const std::string& clip, const ClipInfo& info, const FrameSequence& out,
                  int first, int last, const Progress& progress = {});

}  // namespace mien
