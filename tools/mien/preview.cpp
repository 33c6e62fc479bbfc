#include "preview.hpp"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>

#include "canvas.hpp"
#include "frame_pool.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"
#include "mien/image/byte_curve.hpp"
#include "mien/image/image.hpp"
#include "mien/image/image_view.hpp"
#include "mien/image/srgb.hpp"

namespace mien::cli {
namespace {

// A linear value's 8-bit sRGB code in the previews.
unsigned char preview_code_by_formula(float linear) {
  return static_cast<unsigned char>(std::lround(255.0 * srgb_encode(linear)));
}

// The frame's display window as 8-bit sRGB BGR (outside the data window: black). The codes come
// from the curve's steps (the formula's codes, without a power per value: the previews of a
// 1080p edit read some 80 frames).
cv::Mat display_frame(const std::string& path) {
  static const ByteCurve preview_code(preview_code_by_formula);
  const Image image = read_image(path);
  cv::Mat out(image.display_window.height, image.display_window.width, CV_8UC3, cv::Scalar(0, 0, 0));
  const int channels = image.channel_count();
  for (int y = 0; y < image.data_window.height; ++y)
    for (int x = 0; x < image.data_window.width; ++x) {
      const int ox = x + image.data_window.x - image.display_window.x,
                oy = y + image.data_window.y - image.display_window.y;
      if (ox < 0 || oy < 0 || ox >= out.cols || oy >= out.rows) continue;
      cv::Vec3b& pixel = out.at<cv::Vec3b>(oy, ox);
      for (int c = 0; c < 3; ++c)
        pixel[2 - c] = preview_code(image.at(x, y, std::min(c, channels - 1)));
    }
  return out;
}

void label(cv::Mat& tile, const std::string& text) {
  const double size = std::max(0.35, tile.rows / 500.0);
  const cv::Point at(6, static_cast<int>(18 * size / 0.45));
  cv::putText(tile, text, at, cv::FONT_HERSHEY_SIMPLEX, size, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(tile, text, at, cv::FONT_HERSHEY_SIMPLEX, size, {255, 255, 255}, 1, cv::LINE_AA);
}

// A single-quoted shell word.
std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// make(i) for every i in [0, count), as many at once as there are cores (reading the frames
// was most of the previews' time at 1080p), each batch handed to `take` in order. The first
// exception is rethrown once its batch has ended.
void make_in_batches(size_t count, const std::function<cv::Mat(size_t i)>& make,
                     const std::function<void(const cv::Mat& made)>& take) {
  const size_t batch = static_cast<size_t>(thread_count(0));
  for (size_t first = 0; first < count; first += batch) {
    std::vector<std::future<cv::Mat>> made;
    for (size_t i = first; i < std::min(count, first + batch); ++i)
      made.push_back(std::async(std::launch::async, make, i));
    for (auto& one : made) take(one.get());
  }
}

}  // namespace

std::vector<int> spread_frames(const std::vector<int>& frames, size_t count) {
  std::vector<int> picked;
  count = std::min(count, frames.size());
  for (size_t i = 0; i < count; ++i) picked.push_back(frames[count == 1 ? 0 : i * (frames.size() - 1) / (count - 1)]);
  return picked;
}

void write_contact_sheet(const FrameSequence& source, const FrameSequence& edited,
                         const std::vector<int>& picked, const std::string& path, const Rect& crop) {
  if (picked.empty()) throw Error({path, {}, {}}, "no frames for a contact sheet");
  // Tile i: the source's frames, then the edit's.
  const auto tile_of = [&](size_t i) {
    const bool is_source = i < picked.size();
    const int frame = picked[i % picked.size()];
    cv::Mat tile = display_frame((is_source ? source : edited).path(frame));
    if (!is_empty(crop)) {
      const cv::Rect inside =
          cv::Rect(crop.x, crop.y, crop.width, crop.height) & cv::Rect(0, 0, tile.cols, tile.rows);
      if (!inside.empty()) tile = tile(inside).clone();
    }
    label(tile, (is_source ? "source " : "edit ") + std::to_string(frame));
    return tile;
  };
  std::vector<cv::Mat> tiles;
  make_in_batches(2 * picked.size(), tile_of, [&](const cv::Mat& tile) { tiles.push_back(tile); });
  std::vector<cv::Mat> rows(2);
  cv::hconcat(std::vector<cv::Mat>(tiles.begin(),
                                   tiles.begin() + static_cast<std::ptrdiff_t>(picked.size())),
              rows[0]);
  cv::hconcat(
      std::vector<cv::Mat>(tiles.begin() + static_cast<std::ptrdiff_t>(picked.size()), tiles.end()),
      rows[1]);
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  write_canvas(path, sheet);
}

bool write_before_after_movie(const FrameSequence& source, const FrameSequence& edited,
                              const std::vector<int>& frames, const std::string& path, double fps) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) return false;
  if (frames.empty()) throw Error({path, {}, {}}, "no frames for a movie");
  const cv::Mat first = display_frame(source.path(frames.front()));
  // A 1080p plate side by side made a 3840-pixel movie: each side is reduced to at most
  // kMovieSideWidth pixels wide.
  const double reduction = std::min(1.0, static_cast<double>(kMovieSideWidth) / first.cols);
  const cv::Size side(std::max(1, static_cast<int>(std::lround(first.cols * reduction))),
                      std::max(1, static_cast<int>(std::lround(first.rows * reduction))));
  const auto shown = [&](const cv::Mat& frame) {
    if (side == frame.size()) return frame;
    cv::Mat reduced;
    cv::resize(frame, reduced, side, 0, 0, cv::INTER_AREA);
    return reduced;
  };
  // Even sizes for yuv420p: the side-by-side frame is padded by a pixel where needed.
  const int width = (2 * side.width + 1) / 2 * 2, height = (side.height + 1) / 2 * 2;
  // Written as every output is (mien/base/atomic_file.hpp): a folder or device refused, a link
  // written through, a temporary named by host and process that a dead run's cleanup removes.
  AtomicFile file(path);
  const std::string& temporary = file.temporary_path();
  const std::string command = "ffmpeg -v error -nostdin -y -f rawvideo -pix_fmt bgr24 -s " + std::to_string(width) +
                              "x" + std::to_string(height) + " -framerate " + std::to_string(fps) +
                              " -i - -c:v libx264 -pix_fmt yuv420p -crf 16 " + shell_quote(temporary);
  FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) throw Error({path, {}, {}}, "cannot start ffmpeg");
  // One movie frame: the two EXRs read and shown side by side.
  const auto compose = [&](int frame) {
    cv::Mat both(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
    const cv::Mat before = display_frame(source.path(frame)), after = display_frame(edited.path(frame));
    if (before.size() != first.size() || after.size() != first.size())
      throw Error({edited.path(frame), frame, {}},
                  "frame size differs from the first source frame's");
    shown(before).copyTo(both(cv::Rect(0, 0, side.width, side.height)));
    shown(after).copyTo(both(cv::Rect(side.width, 0, side.width, side.height)));
    return both;
  };
  bool written = true;
  try {
    make_in_batches(
        frames.size(), [&](size_t i) { return compose(frames[i]); },
        [&](const cv::Mat& both) {
          written =
              written && std::fwrite(both.data, 1, both.total() * 3, pipe) == both.total() * 3;
        });
  } catch (...) {
    pclose(pipe);
    throw;
  }
  if (pclose(pipe) != 0 || !written)
    throw Error({path, {}, {}}, "ffmpeg failed to encode the preview");
  file.commit();
  return true;
}

}  // namespace mien::cli
