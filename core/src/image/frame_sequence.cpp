#include "mien/image/frame_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mien/base/error.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

struct FrameToken {
  size_t start = std::string::npos;
  size_t length = 0;
  int padding = 0;
};

// Every frame token of a pattern: runs of '#', runs of '@', and %d / %0Nd.
std::vector<FrameToken> frame_tokens(const std::string& pattern) {
  std::vector<FrameToken> tokens;
  // Only the file name may hold the token: a '#' in a folder name is a folder name.
  const size_t name_start =
      pattern.find_last_of('/') == std::string::npos ? 0 : pattern.find_last_of('/') + 1;
  for (size_t i = name_start; i < pattern.size();) {
    const char c = pattern[i];
    if (c == '#' || c == '@') {
      size_t j = i;
      while (j < pattern.size() && pattern[j] == c) ++j;
      const int run = static_cast<int>(j - i);
      tokens.push_back({i, j - i, c == '#' && run == 1 ? 4 : run});
      i = j;
    } else if (c == '%') {
      // %d, %Nd or %0Nd, read by hand: std::regex trips GCC 12's -Wmaybe-uninitialized in
      // the sanitizer build. More than two digits of width is not a frame token.
      size_t j = i + 1;
      if (j < pattern.size() && pattern[j] == '0') ++j;
      const size_t digits = j;
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
      if (j < pattern.size() && pattern[j] == 'd' && j - digits <= 2) {
        const int width = j > digits ? std::stoi(pattern.substr(digits, j - digits)) : 1;
        tokens.push_back({i, j + 1 - i, std::max(1, width)});
        i = j + 1;
      } else {
        ++i;
      }
    } else {
      ++i;
    }
  }
  return tokens;
}

int parse_frame_number(const std::string& text, const std::string& whole) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), ::isdigit))
    throw Error({{}, {}, "frame range"}, "'" + whole + "' is not a frame range like 1001-1100");
  if (text.size() > 9)
    throw Error({{}, {}, "frame range"},
                "'" + whole + "': frame " + text + " is out of range (frames are 0 to 999999999)");
  return std::stoi(text);
}

}  // namespace

FrameSequence::FrameSequence(const std::string& pattern) : pattern_(pattern) {
  const auto tokens = frame_tokens(pattern);
  if (tokens.empty())
    throw Error({pattern, {}, {}},
                "not a frame sequence pattern (expected ####, @@@@ or %04d in the file name)");
  if (tokens.size() > 1) throw Error({pattern, {}, {}}, "holds more than one frame number token");
  prefix_ = pattern.substr(0, tokens[0].start);
  suffix_ = pattern.substr(tokens[0].start + tokens[0].length);
  padding_ = tokens[0].padding;
}

bool FrameSequence::is_pattern(const std::string& pattern) {
  return !frame_tokens(pattern).empty();
}

std::string FrameSequence::path(int frame) const {
  char number[32];
  if (frame < 0)
    std::snprintf(number, sizeof number, "-%0*d", padding_, -frame);
  else
    std::snprintf(number, sizeof number, "%0*d", padding_, frame);
  return prefix_ + number + suffix_;
}

std::vector<int> FrameSequence::discover() const {
  // The frame token is in the file name, so the prefix's last '/' ends the folder.
  const size_t slash = prefix_.find_last_of('/');
  const fs::path folder =
      slash == std::string::npos ? fs::path(".") : fs::path(prefix_.substr(0, slash + 1));
  const std::string name_prefix = slash == std::string::npos ? prefix_ : prefix_.substr(slash + 1);
  std::vector<int> frames;
  std::error_code error;
  fs::directory_iterator it(folder, error);
  if (error) return frames;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= name_prefix.size() + suffix_.size()) continue;
    if (name.compare(0, name_prefix.size(), name_prefix) != 0) continue;
    if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) continue;
    const std::string digits =
        name.substr(name_prefix.size(), name.size() - name_prefix.size() - suffix_.size());
    if (digits.empty() || digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), ::isdigit))
      continue;
    // Exactly the padding, or wider without a leading zero (frame numbers that outgrow it).
    if (static_cast<int>(digits.size()) < padding_) continue;
    if (static_cast<int>(digits.size()) > padding_ && digits[0] == '0') continue;
    if (entry.is_regular_file(error)) frames.push_back(std::stoi(digits));
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

std::vector<int> parse_frame_range(const std::string& text) {
  std::vector<int> frames;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t dash = part.find('-', 1);
    const int first = parse_frame_number(part.substr(0, dash), text);
    const int last =
        dash == std::string::npos ? first : parse_frame_number(part.substr(dash + 1), text);
    if (last < first)
      throw Error({{}, {}, "frame range"}, "'" + text + "': " + part + " runs backwards");
    if (last - first >= 10'000'000)
      throw Error({{}, {}, "frame range"},
                  "'" + text + "' is too long: " + std::to_string(last - first + 1) +
                      " frames, at most 10000000 in one range");
    for (int f = first; f <= last; ++f) frames.push_back(f);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<FrameGap> find_gaps(const std::vector<int>& frames) {
  std::vector<FrameGap> gaps;
  for (size_t i = 1; i < frames.size(); ++i)
    if (frames[i] > frames[i - 1] + 1) gaps.push_back({frames[i - 1] + 1, frames[i] - 1});
  return gaps;
}

std::string format_frame_range(const std::vector<int>& frames) {
  std::string text;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!text.empty()) text += ",";
    text += std::to_string(frames[i]);
    if (j > i) text += "-" + std::to_string(frames[j]);
    i = j + 1;
  }
  return text;
}

void require_frames_on_disk(const FrameSequence& sequence, const std::vector<int>& frames) {
  std::vector<int> missing;
  std::error_code error;
  for (int frame : frames)
    if (!fs::is_regular_file(sequence.path(frame), error)) missing.push_back(frame);
  if (missing.empty()) return;
  const std::vector<int> on_disk = sequence.discover();
  throw Error(
      {sequence.path(missing.front()), missing.front(), {}},
      "not on disk: " + std::to_string(missing.size()) + " of the " +
          std::to_string(frames.size()) + " frames asked for are missing (" +
          format_frame_range(missing) + "); " + sequence.pattern() + " has " +
          (on_disk.empty() ? std::string("no frames") : "frames " + format_frame_range(on_disk)));
}

SequenceInfo inspect_sequence(const FrameSequence& sequence, bool read_pixels) {
  SequenceInfo info;
  info.frames = sequence.discover();
  info.gaps = find_gaps(info.frames);
  bool have_first = false;
  for (int frame : info.frames) {
    try {
      const ImageHeader header = read_image_header(sequence.path(frame));
      if (!have_first) {
        info.first = header;
        have_first = true;
      } else if (!header.same_layout(info.first)) {
        info.differing_frames.push_back(frame);
      }
      if (read_pixels) {
        const Image image = read_image(sequence.path(frame));
        const size_t bad = static_cast<size_t>(std::count_if(
            image.pixels.begin(), image.pixels.end(), [](float v) { return !std::isfinite(v); }));
        if (bad > 0) info.non_finite.push_back({frame, bad});
      }
    } catch (const Error& error) {
      info.unreadable.push_back(error.what());
    }
  }
  return info;
}

}  // namespace mien
