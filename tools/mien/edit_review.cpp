#include "edit_review.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mien/image/frame_rate.hpp"
#include "mien/image/image_view.hpp"
#include "mien/pixels/edit_frames.hpp"
#include "preview.hpp"

namespace mien::cli {

EditReview review_edit(const FitSidecar& fit, const RetimeSidecar& retime,
                       const std::vector<int>& frames, double fps) {
  EditReview review;
  if (frames.empty()) return review;
  const auto change = [&](int t) -> Eigen::VectorXd {
    return find_retime_frame(retime, t)->target_beta - fit.find(t)->beta;  // the edit's frames
  };
  double largest = -1;
  for (const int t : frames) {
    if (!edit_leaves_frame_alone(fit, retime, t)) review.section.push_back(t);
    const double size = change(t).norm();
    if (size > largest) largest = size, review.peak = t;
  }
  if (review.section.empty()) review.section = frames;
  // Six across the section; the one nearest the peak is the peak.
  review.sheet = spread_frames(review.section, 6);
  auto nearest = std::min_element(review.sheet.begin(), review.sheet.end(), [&](int a, int b) {
    return std::abs(a - review.peak) < std::abs(b - review.peak);
  });
  *nearest = review.peak;
  std::sort(review.sheet.begin(), review.sheet.end());
  review.sheet.erase(std::unique(review.sheet.begin(), review.sheet.end()), review.sheet.end());

  // The fastest step of the source position, else the fastest change of the edit.
  size_t at = 0;
  double fastest_step = 1;
  for (size_t i = 1; i < frames.size(); ++i) {
    const double step = find_retime_frame(retime, frames[i])->source_position -
                        find_retime_frame(retime, frames[i - 1])->source_position;
    if (step > fastest_step) fastest_step = step, at = i;
  }
  if (at == 0) {
    double fastest_change = -1;
    for (size_t i = 1; i < frames.size(); ++i)
      if (const double d = (change(frames[i]) - change(frames[i - 1])).norm(); d > fastest_change)
        fastest_change = d, at = i;
  }
  const size_t count = std::min<size_t>(12, frames.size());
  const size_t first = std::min(at >= 6 ? at - 6 : 0, frames.size() - count);
  review.fastest.assign(frames.begin() + static_cast<std::ptrdiff_t>(first),
                        frames.begin() + static_cast<std::ptrdiff_t>(first + count));

  const int margin = static_cast<int>(std::lround(fps));
  for (const int t : frames)
    if (t >= review.section.front() - margin && t <= review.section.back() + margin)
      review.movie.push_back(t);
  return review;
}

EditReview review_edit(const std::string& fit_path, const std::string& retime_path,
                       const std::vector<int>& frames) {
  const FitSidecar fit = read_fit_sidecar(fit_path);
  const double fps = fit.frame_rate.value_or(kAssumedFrameRate);  // the shot's rate
  return review_edit(fit, read_retime_sidecar(retime_path), frames, fps);
}

void write_edit_previews(const FrameSequence& source, const FrameSequence& edited,
                         const FaceBoxes& faces, const std::string& fit_path,
                         const std::string& retime_path, const std::vector<int>& frames,
                         const std::string& folder) {
  const EditReview review = review_edit(fit_path, retime_path, frames);
  const double fps =
      read_fit_sidecar(fit_path).frame_rate.value_or(kAssumedFrameRate);  // the shot's rate
  const auto in_folder = [&](const char* name) {
    return (std::filesystem::path(folder) / name).string();
  };
  write_contact_sheet(source, edited, review.sheet, in_folder("contact_sheet.png"));
  std::string shown;
  for (const int frame : review.sheet) shown += (shown.empty() ? "" : ", ") + std::to_string(frame);
  std::printf(
      "wrote %s (frames %s of the edited section %d-%d, peak %d: source above, edit below)\n",
      in_folder("contact_sheet.png").c_str(), shown.c_str(), review.section.front(),
      review.section.back(), review.peak);
  write_contact_sheet(source, edited, review.fastest, in_folder("fastest.png"),
                      face_box(faces, review.fastest));
  std::printf("wrote %s (frames %d-%d, where the source position moves fastest; the face)\n",
              in_folder("fastest.png").c_str(), review.fastest.front(), review.fastest.back());
  if (write_before_after_movie(source, edited, review.movie, in_folder("before_after.mp4"), fps))
    std::printf("wrote %s (source | edit, frames %d-%d, %s fps)\n",
                in_folder("before_after.mp4").c_str(), review.movie.front(), review.movie.back(),
                format_frame_rate(fps).c_str());
  else
    std::printf("no before_after.mp4: ffmpeg is not installed\n");
}

Rect matte_box(const Image& flow) {
  const Rect window = window_in_image_coordinates(flow);
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  for (int y = 0; y < flow.data_window.height; ++y)
    for (int x = 0; x < flow.data_window.width; ++x)
      if (flow.at(x, y, 3) > 0) {
        x0 = std::min(x0, x + window.x), x1 = std::max(x1, x + window.x);
        y0 = std::min(y0, y + window.y), y1 = std::max(y1, y + window.y);
      }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

Rect face_box(const FaceBoxes& faces, const std::vector<int>& frames) {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, width = faces.width, height = faces.height;
  for (const int t : frames) {
    Rect box;
    if (const auto found = faces.of_frame.find(t); found != faces.of_frame.end()) {
      box = found->second;
    } else if (faces.flow) {
      const Image flow = read_image(faces.flow->path(t));
      box = matte_box(flow);
      width = flow.display_window.width, height = flow.display_window.height;
    }
    if (box.width <= 0 || box.height <= 0) continue;
    x0 = std::min(x0, box.x), x1 = std::max(x1, box.x + box.width - 1);
    y0 = std::min(y0, box.y), y1 = std::max(y1, box.y + box.height - 1);
  }
  if (x1 < 0) return {};
  const int grow_x = (x1 - x0 + 1) / 10, grow_y = (y1 - y0 + 1) / 10;
  return intersect({x0 - grow_x, y0 - grow_y, x1 - x0 + 1 + 2 * grow_x, y1 - y0 + 1 + 2 * grow_y},
                   {0, 0, width, height});
}

}  // namespace mien::cli
