// Frame sequences as pipeline TDs type them, with oiiotool's and Nuke's syntax:
//   shot.####.exr     one digit per '#' (a lone '#' means four digits, as in oiiotool)
//   shot.@@@@.exr     one digit per '@'
//   shot.%04d.exr     printf style
// and frame ranges "1001-1100", "7", or lists of them "1-10,20-30". Frame numbers wider
// than the padding are written in full (frame 12345 of shot.####.exr is shot.12345.exr).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mien/image/image.hpp"

namespace mien {

class FrameSequence {
 public:
  // Parses a pattern; throws mien::Error when it holds no frame token or more than one.
  explicit FrameSequence(const std::string& pattern);

  const std::string& pattern() const { return pattern_; }
  int padding() const { return padding_; }
  // What comes before the frame number (folder included) and after it.
  const std::string& prefix() const { return prefix_; }
  const std::string& suffix() const { return suffix_; }
  std::string path(int frame) const;

  // Frames present on disk, ascending: files in the pattern's folder whose name is the
  // prefix, a frame number of the pattern's padding, and the suffix.
  std::vector<int> discover() const;

  // True when `pattern` holds a frame token (###, @@@, %0Nd); a plain file name does not.
  static bool is_pattern(const std::string& pattern);

 private:
  std::string pattern_;
  std::string prefix_;  // everything before the frame token, folder included
  std::string suffix_;
  int padding_ = 0;
};

// "1001-1100", "7" or "1-10,20-30" -> ascending frames without repeats.
std::vector<int> parse_frame_range(const std::string& text);

// Runs of consecutive missing frames between the first and last of `frames` (ascending).
struct FrameGap {
  int first = 0;
  int last = 0;
};
std::vector<FrameGap> find_gaps(const std::vector<int>& frames);

// A frame range as text, runs collapsed: {1,2,3,7,8} -> "1-3,7-8".
std::string format_frame_range(const std::vector<int>& frames);

// Throws mien::Error naming the first of `frames` that is not a file on disk (its path and
// frame), how many of them are missing and which frames the sequence does have: a long run
// asked for a range past the last frame fails before it starts, not after working up to it.
void require_frames_on_disk(const FrameSequence& sequence, const std::vector<int>& frames);

// What `mien seq info` reports: the frames on disk and the header of each (read without
// the pixels), with the frames whose resolution, channels or windows differ from the first.
// With `read_pixels`, every frame's pixels are read too: a truncated or corrupt frame is
// then unreadable, and the NaN and infinite values of each frame are counted.
struct NonFiniteFrame {
  int frame = 0;
  size_t values = 0;  // channel values that are NaN or ±infinity
};
struct SequenceInfo {
  std::vector<int> frames;
  std::vector<FrameGap> gaps;
  ImageHeader first;                       // header of the first frame found
  std::vector<int> differing_frames;       // frames whose header differs from the first
  std::vector<std::string> unreadable;     // "path: reason" for frames that could not be read
  std::vector<NonFiniteFrame> non_finite;  // with read_pixels: frames holding NaN or infinity
};
SequenceInfo inspect_sequence(const FrameSequence& sequence, bool read_pixels = false);

}  // namespace mien
